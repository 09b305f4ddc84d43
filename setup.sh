#!/usr/bin/env bash
# Installs what is missing (Debian 12 packages only), builds Crater, then runs what you ask for:
#   bash setup.sh quick   the main job: the quick sensitivity campaign on 2 MPI ranks
#   bash setup.sh test    every test (ctest, all labels), then unit/oracle/badinput under ASan+UBSan
#   bash setup.sh build   build only
set -euo pipefail
cd "$(dirname "$0")"
what="${1:-build}"

packages=(build-essential cmake pkg-config libeigen3-dev libgsl-dev libhdf5-dev nlohmann-json3-dev catch2
          libopenmpi-dev openmpi-bin libcli11-dev python3 python3-matplotlib python3-h5py python3-numpy)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}" >&2
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$(nproc)"

# Everything here runs as root: Open MPI needs these to allow it.
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
case "$what" in
  build) ;;
  quick)
    mpirun --oversubscribe -np 2 build/crater study run designs/campaigns/quick.json --out results/quick ;;
  test)
    ctest --test-dir build --output-on-failure
    # The unit, oracle and bad-input tests once more under AddressSanitizer + UBSan (Debug build).
    cmake -S . -B build-sanitize -DCMAKE_BUILD_TYPE=Debug -DCRATER_SANITIZE=ON -DCRATER_NATIVE=OFF
    cmake --build build-sanitize -j"$(nproc)" --target crater test_unit test_oracle test_badinput
    # Leak checking is off: Open MPI's components (dlopen'ed, unloaded at MPI_Finalize) leave
    # allocations LeakSanitizer reports against "<unknown module>", which no suppression can name.
    # Address and undefined-behaviour errors still abort the tests.
    ASAN_OPTIONS=detect_leaks=0 ctest --test-dir build-sanitize -L "unit|oracle|badinput" --output-on-failure ;;
  *)
    echo "usage: bash setup.sh [build|quick|test]" >&2
    exit 2 ;;
esac
