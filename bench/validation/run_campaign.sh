#!/usr/bin/env bash
# Runs the validation campaign (issue 7): sph-batch on each campaign batch file, coarse level
# first, then regenerates the report (docs/validation_campaign.md, docs/img/campaign_*.png) and
# the impact model fitted on the campaign (data/models/dropwall_fit_campaign_res<L>.json with its
# folder: fit report, points, plots, regime map, the table it was fitted on).
#
#   nice -n 19 bench/validation/run_campaign.sh --level 16 --threads 1     # coarse level only
#   bench/validation/run_campaign.sh --level all --threads 2                # everything, in order
#   bench/validation/run_campaign.sh --level 24 --stop-after 3              # a piece: 3 cases, then the report
#   bench/validation/run_campaign.sh --report-only                          # the report from what has run
#
# It builds nothing: build sph-batch, impact-fit and impact-eval first
# (cmake --build build/release --target sph-batch impact-fit impact-eval) or point --build /
# SPH_BUILD_DIR at a build folder. It commits nothing.
#
# Resume: sph-batch writes every table atomically and skips the cases whose record in
# RESULTS/resN/cases/<hash>.json says ok, so killing this script (or the machine) at any
# moment and running the same command again continues with the next unfinished case. The
# case that was running resumes from its last save (sph-batch writes RESULTS/resN/partial/
# <hash>.h5 every 10 minutes of wall time, docs/batch.md) when a build of the same code runs
# it again (same build fingerprint: solver sources and compiler settings; commits of docs or
# scripts do not change it), and starts over otherwise. Cases that failed (e.g. the contact angles the 3-D
# wetting calibration refuses) are retried on every run; they fail again in milliseconds.
# A lock (RESULTS/.lock) keeps two copies from running batches into the same tables at once
# (--report-only takes no lock: the tables are replaced atomically). The lock is held by
# sph-batch too, so stop a run by its process group: kill -- -PGID.
#
# Options (environment variables in brackets):
#   --level 16|24|32|40|48|all
#                          which resolution(s) to run, all = 16, 24, 32, 40, 48 in that order
#                          (what each target needs: bench/validation/campaign/README.md) [SPH_CAMPAIGN_LEVEL]
#   --threads N            OpenMP threads per case (sph-batch --threads) [SPH_CAMPAIGN_THREADS]
#   --ranks N              run N cases at once as MPI ranks: MPIEXEC -np N MPIEXEC_FLAGS sph-batch
#                          (sph-batch built with MPI; ranks take cases one at a time and write the
#                          same tables as one rank) [SPH_CAMPAIGN_RANKS, default 1; SPH_MPIEXEC, default
#                          mpirun; SPH_MPIEXEC_FLAGS, e.g. "--oversubscribe" or a hostfile]. Two
#                          ranks x 1 thread should finish a level sooner than 1 rank x 2 threads
#                          on two cores, since a D/dx = 24 wet case runs only 1.78x faster on 2
#                          threads than on 1 (docs/performance.md; not timed as a whole level).
#                          As root, Open MPI also wants OMPI_ALLOW_RUN_AS_ROOT=1 and
#                          OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 in the environment
#   --build DIR            build folder holding apps/sph-batch [SPH_BUILD_DIR, default build/release]
#   --results DIR          result tables [SPH_CAMPAIGN_RESULTS, default bench/validation/campaign/results]
#   --docs DIR             report output [SPH_CAMPAIGN_DOCS, default docs]
#   --models DIR           the fitted model's folder [SPH_CAMPAIGN_MODELS, default data/models]
#   --stop-after N         at most N cases per batch in this call (sph-batch --stop-after; per rank
#                          with --ranks)
#   --no-report            run the batches only
#   --report-only          regenerate the report only
# Exit status: 0 done (failed cases are rows of the tables), 1 usage, 3 another copy holds the
# lock, else the failing step's status.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/../.." && pwd)"
level="${SPH_CAMPAIGN_LEVEL:-16}"
threads="${SPH_CAMPAIGN_THREADS:-}"
ranks="${SPH_CAMPAIGN_RANKS:-1}"
mpiexec="${SPH_MPIEXEC:-mpirun}"
build="${SPH_BUILD_DIR:-$root/build/release}"
results="${SPH_CAMPAIGN_RESULTS:-$here/campaign/results}"
docs="${SPH_CAMPAIGN_DOCS:-$root/docs}"
models="${SPH_CAMPAIGN_MODELS:-$root/data/models}"
python="${SPH_PYTHON:-/usr/bin/python3}"
stop_after=""
run_batches=1
run_report=1

usage() { sed -n '2,/^set -euo/p' "$0" | grep '^#' | sed 's/^# \{0,1\}//'; }

while [ $# -gt 0 ]; do
  case "$1" in
    --level) level="${2:?--level needs a value}"; shift 2 ;;
    --threads) threads="${2:?--threads needs a value}"; shift 2 ;;
    --ranks) ranks="${2:?--ranks needs a value}"; shift 2 ;;
    --build) build="${2:?--build needs a value}"; shift 2 ;;
    --results) results="${2:?--results needs a value}"; shift 2 ;;
    --docs) docs="${2:?--docs needs a value}"; shift 2 ;;
    --models) models="${2:?--models needs a value}"; shift 2 ;;
    --stop-after) stop_after="${2:?--stop-after needs a value}"; shift 2 ;;
    --no-report) run_report=0; shift ;;
    --report-only) run_batches=0; shift ;;
    -h|--help) usage; exit 0 ;;
    *) echo "run_campaign: unknown argument $1" >&2; usage >&2; exit 1 ;;
  esac
done

if ! [[ "$ranks" =~ ^[1-9][0-9]*$ ]]; then
  echo "run_campaign: --ranks must be a whole number >= 1, got $ranks" >&2
  exit 1
fi

case "$level" in
  16|24|32|40|48) levels=("$level") ;;
  all) levels=(16 24 32 40 48) ;;
  *) echo "run_campaign: --level must be 16, 24, 32, 40, 48 or all, got $level" >&2; exit 1 ;;
esac

if [ "$run_batches" = 1 ]; then
  # The tables are replaced atomically, so the report may read them while a batch runs; only
  # two batch runs must not share them.
  mkdir -p "$results"
  exec 9>"$results/.lock"
  if ! flock -n 9; then
    echo "run_campaign: another run holds $results/.lock; not starting a second one" >&2
    exit 3
  fi
  exe="$build/apps/sph-batch"
  if [ ! -x "$exe" ]; then
    echo "run_campaign: $exe not found; build it first: cmake --build $build --target sph-batch" >&2
    exit 1
  fi
  for L in "${levels[@]}"; do
    args=("$here/campaign/campaign_res$L.json" -o "$results/res$L")
    [ -n "$threads" ] && args+=(--threads "$threads")
    [ -n "$stop_after" ] && args+=(--stop-after "$stop_after")
    launch=()
    if [ "$ranks" -gt 1 ]; then
      # shellcheck disable=SC2206  # the flags are words on purpose
      launch=("$mpiexec" -np "$ranks" ${SPH_MPIEXEC_FLAGS:-})
    fi
    echo "run_campaign: D/dx = $L: ${launch[*]} $exe ${args[*]}  ($(date -u +%FT%TZ))"
    "${launch[@]}" "$exe" "${args[@]}"
  done
fi

if [ "$run_report" = 1 ]; then
  dirs=()
  for L in 16 24 32 40 48; do dirs+=("$results/res$L"); done
  # Studies (a level's cases with one input changed, e.g. runlength_res24: t*_end = 6) are
  # reported in their own subsection, beside the levels.
  studies=()
  for s in "$results"/runlength_res*; do [ -d "$s" ] && studies+=("$s"); done
  # Sensitivity studies (a level case with inputs changed, e.g. sensitivity_res24: the wall's
  # slip, no surface tension) are shown in §5, beside the crown-radius fits.
  sensitivity=()
  for s in "$results"/sensitivity_res*; do [ -d "$s" ] && sensitivity+=("$s"); done
  "$python" "$here/campaign_report.py" "${dirs[@]}" -o "$docs" --levels 16,24,32,40,48 \
    --studies "${studies[@]}" --sensitivity "${sensitivity[@]}" \
    --impact-bin "$build/libimpactmodel" \
    --models "$models"
fi
