#!/usr/bin/env bash
# Runs the throughput benchmark (3-D water cube in a tank, ~30k/300k/1M fluid particles,
# 1 and 2 threads) and rewrites the table in docs/performance.md.
#   bench/run_throughput.sh
set -euo pipefail
cd "$(dirname "$0")/.."
cmake --preset release > /dev/null
cmake --build --preset release --target sph_throughput_bench -j"$(nproc)"
mkdir -p docs/data
./build/release/bench/throughput/sph_throughput_bench --benchmark_format=json \
  --benchmark_repetitions=5 \
  --benchmark_out=docs/data/throughput.json --benchmark_out_format=json > /dev/null
/usr/bin/python3 bench/throughput/throughput_table.py docs/data/throughput.json
