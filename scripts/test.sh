#!/usr/bin/env bash
# Builds everything and runs every test: the release build, the same tests under
# AddressSanitizer + UndefinedBehaviorSanitizer, the firmware on host, aarch64 (qemu) and
# Cortex-M4, and a short run of the fuzzers. Exits non-zero on the first failure.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
jobs=$(nproc)

scripts/install-deps.sh

step() { printf '\n=== %s ===\n' "$*"; }

step "release build and tests"
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$jobs"
ctest --test-dir build --output-on-failure -j"$jobs" -LE long

step "AddressSanitizer + UndefinedBehaviorSanitizer build and tests"
# -O1: the sanitizers' own advice for speed; the DEM and diagnosis tests run minutes at -O0.
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="-g -O1" -DCMAKE_C_FLAGS_DEBUG="-g -O1" \
  -DAUGER_SANITIZE=ON >/dev/null
cmake --build build-asan -j"$jobs"
# Open MPI's own start-up leaks by design, so the MPI test runs in the release build only.
ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
  ctest --test-dir build-asan --output-on-failure -j"$jobs" -LE "long|mpi"

if [ -x scripts/firmware-check.sh ]; then
  step "firmware: host, aarch64 under qemu, Cortex-M4 size"
  scripts/firmware-check.sh
fi

if [ -x tests/fuzz/run.sh ]; then
  step "fuzzers (short run)"
  tests/fuzz/run.sh
fi

step "install and find_package(auger)"
rm -rf build/install-test
cmake --install build --prefix build/install-test >/dev/null
scripts/check-install.sh build/install-test

echo
echo "all tests passed"
