#!/usr/bin/env bash
# The crown base against resolution in 2-D (docs/validation.md §3): runs crown_base_2d.json
# with sph-batch into bench/validation/crown_base_2d/results (resumes: finished cases are
# skipped by their records, a case in progress resumes from its 10-minute save under the same
# build), then writes docs/crown_base_2d.md and docs/img/crown_base_2d.png.
#
#   bench/validation/crown_base_2d/run.sh [--threads N] [--build DIR] [--sheet] [--sensitivity]
#
# --sheet: also measure the crown sheet's thickness. The table run keeps no snapshots (they
# are 20-140 MB a level), so the batch runs again with --snapshots into snapshots_run/ (local,
# not committed; resumable the same way, and the same run: same inputs, same code), and
# bench/validation/sheet_thickness.py writes results/sheet_thickness.csv, which the page then shows. Needs
# the sph_snapshot_csv program (cmake --build build/release --target sph_snapshot_csv).
#
# --sensitivity: also run sensitivity.json (the case at D/dx = 25 and 35 with the viscosity
# x 1/4 and x 4, the sound speed x 2 and no surface tension: what the late base answers to;
# and the ideal case, no surface tension at viscosity x 1/4, with the sound speed x 2 and with
# no density diffusion or half of it, and with h = 1.6 dx)
# into sensitivity_results/ (committed, resumable alike); the page shows it whenever that
# table exists. About 12 min on one thread beside a two-thread 3-D case.
#
# Cost (measured 2026-12-24, one thread beside a two-thread campaign case): D/dx = 25, 35, 50,
# 75 in 22 s, 81 s, 349 s and 1 513 s (25 min). It builds nothing: cmake --build build/release
# --target sph-batch.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/../../.." && pwd)"
threads=1
sheet=0
sensitivity=0
build="${SPH_BUILD_DIR:-$root/build/release}"
while [[ $# -gt 0 ]]; do
  case "$1" in
    --threads) threads="$2"; shift 2 ;;
    --build) build="$2"; shift 2 ;;
    --sheet) sheet=1; shift ;;
    --sensitivity) sensitivity=1; shift ;;
    -h|--help) sed -n '2,22p' "${BASH_SOURCE[0]}"; exit 0 ;;
    *) echo "crown_base_2d/run.sh: unknown option '$1' (allowed: --threads N, --build DIR, --sheet, --sensitivity)" >&2; exit 2 ;;
  esac
done
exe="$build/apps/sph-batch"
[[ -x "$exe" ]] || { echo "crown_base_2d/run.sh: $exe not found; build it first: cmake --build $build --target sph-batch" >&2; exit 1; }
"$exe" "$here/crown_base_2d.json" -o "$here/results" --threads "$threads"
if [[ $sheet == 1 ]]; then
  tool="$build/bench/validation/sph_snapshot_csv"
  [[ -x "$tool" ]] || { echo "crown_base_2d/run.sh: $tool not found; build it first: cmake --build $build --target sph_snapshot_csv" >&2; exit 1; }
  "$exe" "$here/crown_base_2d.json" -o "$here/snapshots_run" --threads "$threads" --snapshots
  /usr/bin/python3 "$here/../sheet_thickness.py" "$here/snapshots_run" --csv-tool "$tool" -o "$here/results/sheet_thickness.csv"
fi
if [[ $sensitivity == 1 ]]; then
  "$exe" "$here/sensitivity.json" -o "$here/sensitivity_results" --threads "$threads"
fi
extra=()
[[ -f "$here/sensitivity_results/outcomes.json" ]] && extra=(--sensitivity "$here/sensitivity_results")
/usr/bin/python3 "$here/report.py" "$here/results" -o "$root/docs" "${extra[@]}"
