#!/usr/bin/env bash
# Installs the Debian 12 packages this project builds and tests with, and only those that
# are missing, so running it twice is cheap. Needs root (or sudo) the first time.
#
#   scripts/install-deps.sh            # everything (build, tests, MPI, plots)
#
# The list is the single source of truth for third-party dependencies; cmake/Dependencies.cmake
# finds exactly these.
set -euo pipefail

packages=(
  build-essential cmake pkg-config git
  libeigen3-dev            # small vectors in the solver; least squares in the model fit
  libsundials-dev          # ODE sub-models of the impact model (CVODE/ARKODE)
  nlohmann-json3-dev       # case, batch, outcome and model files
  libhdf5-dev              # particle snapshots, checkpoints, time series
  libgtest-dev libgmock-dev  # every test
  libbenchmark-dev         # bench/
  libomp-dev               # OpenMP runtime headers (GCC ships libgomp itself)
  libopenmpi-dev openmpi-bin  # sph-batch across ranks
  gfortran                 # the Fortran module of libimpactmodel
  python3 python3-numpy python3-matplotlib  # report plots in docs/ (never needed by the libraries)
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages already installed"
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
sudo_cmd=""
if [ "$(id -u)" -ne 0 ]; then sudo_cmd="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$sudo_cmd apt-get update -qq
$sudo_cmd apt-get install -y -qq --no-install-recommends "${missing[@]}"
