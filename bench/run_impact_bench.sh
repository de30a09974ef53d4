#!/usr/bin/env bash
# Runs the 3-D wet-wall impact benchmark (bench/impact/impact_bench.cpp: surface tension and
# wall adhesion on, quarter domain) at the given resolutions and thread counts, and rewrites
# its table in docs/performance.md.
#   bench/run_impact_bench.sh                              # D/dx 24 and 40, 1 and 2 threads, 2 repetitions
#   RESOLUTIONS="24 32 40" THREADS=2 REPS=3 STEPS=20 bench/run_impact_bench.sh
#   BUILD_DIR=build/h-perf bench/run_impact_bench.sh
# Resumable like run_spheric.sh: each run leaves docs/data/impact/res<R>_t<threads>_r<rep>.<binary
# hash>.json and a run whose file exists for the same binary is skipped. Repetitions are the
# outer loop, so a disturbance of the shared machine hits every configuration alike.
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD=${BUILD_DIR:-build/release}
RESOLUTIONS=${RESOLUTIONS:-"24 40"}
THREADS=${THREADS:-"1 2"}
REPS=${REPS:-2}
STEPS=${STEPS:-20}
cmake -S . -B "$BUILD" -DCMAKE_BUILD_TYPE=Release > /dev/null
cmake --build "$BUILD" --target sph_impact_bench -j2
BIN=$BUILD/bench/impact/sph_impact_bench
HASH=$(sha256sum "$BIN" | cut -c1-12)
OUT=docs/data/impact
mkdir -p "$OUT"
for rep in $(seq 1 "$REPS"); do
  for res in $RESOLUTIONS; do
    for t in $THREADS; do
      f=$OUT/res${res}_t${t}_r${rep}.$HASH.json
      if [[ -s $f ]]; then echo "have $f"; continue; fi
      echo "run resolution=$res threads=$t rep=$rep"
      "$BIN" --resolution "$res" --threads "$t" --steps "$STEPS" --out "$f.tmp" > /dev/null
      mv "$f.tmp" "$f"
    done
  done
done
/usr/bin/python3 bench/impact/impact_table.py "$OUT"/*."$HASH".json
