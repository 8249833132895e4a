#!/usr/bin/env bash
# Installs what fracas needs on Debian bookworm. Idempotent: quiet when all is there.
set -euo pipefail

packages=(
  libdeal.ii-dev   # deal.II 9.4.1 with Trilinos, p4est, METIS, HDF5, Open MPI, Boost, gmsh's library
  libgmsh-dev gmsh # mesh generation through the gmsh C++ API
  cmake ninja-build g++
  numdiff          # comparison of test output at stated tolerances
  libgtest-dev     # unit tests of the laws
  libxml2-utils    # xmllint, for the output tests
  python3 python3-numpy python3-matplotlib # benchmark plots and analyses in contrib/
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

echo "install-dependencies: installing ${missing[*]}"
sudo_cmd=""
if [ "$(id -u)" -ne 0 ]; then
  sudo_cmd="sudo"
fi
export DEBIAN_FRONTEND=noninteractive
$sudo_cmd apt-get update -qq
$sudo_cmd apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
