#!/bin/bash
# Builds LAMMPS with the MACHDYN package from Debian's own source package (Debian's binary
# package leaves MACHDYN out) into a folder OUTSIDE the repository: nothing of LAMMPS is vendored.
#   bash bench/machdyn/build_lammps.sh [PREFIX]     (default PREFIX: ../lammps-machdyn beside the checkout)
# Prints the path of the lmp_smd binary on its last line.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
repo="$(cd "$here/../.." && pwd)"
prefix="${1:-$(dirname "$repo")/lammps-machdyn}"
mkdir -p "$prefix"
prefix="$(cd "$prefix" && pwd)"
case "$prefix/" in "$repo"/*) echo "build_lammps.sh: $prefix is inside the repository; choose a folder outside it" >&2; exit 2 ;; esac
binary="$prefix/build/lmp_smd"
if [ -x "$binary" ]; then echo "$binary"; exit 0; fi

export DEBIAN_FRONTEND=noninteractive
need=()
for p in cmake ninja-build g++ libeigen3-dev libopenmpi-dev openmpi-bin dpkg-dev; do
  dpkg -s "$p" >/dev/null 2>&1 || need+=("$p")
done
if [ ${#need[@]} -gt 0 ]; then apt-get update -qq && apt-get install -y -qq "${need[@]}" >/dev/null; fi

# A private deb-src list made from the machine's own deb sources (the system's lists stay untouched).
sources="$prefix/deb-src.sources"
if [ -f /etc/apt/sources.list.d/debian.sources ]; then
  sed 's/^Types: deb$/Types: deb-src/' /etc/apt/sources.list.d/debian.sources > "$sources"
  list_opts=(-o "Dir::Etc::SourceList=/dev/null" -o "Dir::Etc::SourceParts=$prefix/parts")
  mkdir -p "$prefix/parts" && cp "$sources" "$prefix/parts/debian.sources"
else
  grep '^deb ' /etc/apt/sources.list | sed 's/^deb /deb-src /' > "$prefix/deb-src.list"
  list_opts=(-o "Dir::Etc::SourceList=$prefix/deb-src.list" -o "Dir::Etc::SourceParts=/dev/null")
fi
cd "$prefix"
mkdir -p "$prefix/lists/partial"
if ! ls -d lammps-*/ >/dev/null 2>&1; then
  apt-get "${list_opts[@]}" -o "Dir::State::Lists=$prefix/lists" update -qq
  apt-get "${list_opts[@]}" -o "Dir::State::Lists=$prefix/lists" source --download-only lammps >/dev/null
  dpkg-source -x --no-check lammps_*.dsc >/dev/null
fi
src="$(ls -d "$prefix"/lammps-*/ | head -1)"
mkdir -p "$prefix/build" && cd "$prefix/build"
cmake "$src/cmake" -G Ninja -D CMAKE_BUILD_TYPE=Release -D BUILD_MPI=on -D BUILD_OMP=on \
      -D PKG_MACHDYN=on -D DOWNLOAD_EIGEN3=off -D LAMMPS_MACHINE=smd >/dev/null
ninja -j2 >/dev/null
echo "$binary"
