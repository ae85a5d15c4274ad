#!/usr/bin/env bash
# Installs every Debian 12 package erodem needs (build, run, tests, post-processing).
# Safe to run any number of times: it asks apt only for what is missing.
#   --cluster: also a single-node SLURM for the workflow's cluster tests (scripts/slurm-local.sh,
#              ctest -L cluster, docs/study.md); a user's cluster has its own
set -euo pipefail

packages=(
  build-essential cmake pkg-config git
  libliggghts-dev liggghts          # LIGGGHTS 3.8 library, headers and executable
  liggghts-doc                      # LIGGGHTS examples the tests run unchanged (superquadric tutorial)
  openfoam                          # OpenFOAM v1912 binaries (blockMesh, simpleFoam, ...)
  libeigen3-dev                     # linear algebra in coupling/
  libhdf5-dev                       # serial HDF5 with the C++ API (field.h5)
  libopenmpi-dev openmpi-bin        # MPI (same flavour as Debian's LIGGGHTS)
  libvtk9-dev                       # vtkOpenFOAMReader for foam2h5
  libgtest-dev                      # unit tests
  python3 python3-numpy python3-matplotlib python3-h5py  # scripts (system interpreter)
  python3-vtk9                      # post-processing: LIGGGHTS VTK mesh dumps (erodem.post)
  python3-scipy                     # tests: independent quadratures and special functions
  snakemake                         # batch studies
)
for arg in "$@"; do
  case "$arg" in
    --cluster) packages+=(slurm-wlm munge) ;;   # slurmctld, slurmd, clients; munged
    *) echo "install-deps: error: unknown option '$arg' (allowed: --cluster)" >&2; exit 2 ;;
  esac
done

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q
$SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
