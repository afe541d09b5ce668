#!/usr/bin/env bash
# Installs the Debian 12 packages ISPG needs, only those missing (quick when all are there).
set -euo pipefail
packages=(
  cmake ninja-build g++ pkg-config
  trilinos-all-dev libptscotch-dev libscotch-dev   # Tpetra, Belos, MueLu, Ifpack2, Zoltan2 (+ the Scotch libs its CMake config names)
  libcgal-dev libeigen3-dev                        # free-surface reconstruction, small dense algebra
  libhdf5-openmpi-dev libopenmpi-dev openmpi-bin   # parallel HDF5 output, MPI
  libgmsh-dev gmsh                                 # geometry import
  libgtest-dev                                     # unit tests
  python3-numpy python3-matplotlib python3-h5py    # plots and output checks (Debian's /usr/bin/python3)
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install_dependencies: all ${#packages[@]} packages present"
  exit 0
fi
echo "install_dependencies: installing ${missing[*]}"
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q
$SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
