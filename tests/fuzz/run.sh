#!/bin/sh
# Builds the libFuzzer targets of the parsers with clang++ and runs each briefly: candump, Vector
# ASC and BLF logs, DBC, measured CSV, the .augtab table a controller loads (fuzz_augtab) and the
# DEM checkpoint reader (fuzz_checkpoint, which compiles the DEM engine in: a few minutes). The
# DEM scenario target runs as the test_fuzz_scenario unit test.
#   tests/fuzz/run.sh [seconds per target, default 20] [build folder, default build-fuzz] ["targets"]
# ("targets": some of candump asc blf dbc measured augtab checkpoint, in one argument; default all.)
# Exit status non-zero when a target crashes (the crashing input is left in the build folder).
set -eu
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
seconds=${1:-20}
out=${2:-$root/build-fuzz}
mkdir -p "$out"
CXX=${CXX_FUZZ:-clang++}
flags="-std=c++17 -O1 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined -I$root/logger/include -I$root/estimator/core/include -I$root/estimator/host/include"
lib="$root/logger/src/can/frame.cpp $root/logger/src/can/candump.cpp $root/logger/src/can/dbc.cpp $root/logger/src/can/decoder.cpp"
# The sources of a library, as its CMakeLists.txt lists them (add_library(NAME ... )).
sources_of() {
  sed -n "/^add_library($2\$/,/^)/s|^  \([a-z_/]*src/.*\.cpp\)\$|$root/$1/\1|p" "$root/$1/CMakeLists.txt"
}
estimator="$(sources_of estimator auger_estimator_core) $(sources_of estimator auger_estimator)"
dem="$(sources_of dem_offline auger_dem)"
status=0
# The plant file's reader is not run here: libFuzzer (clang) still stops at assumptions inside
# Debian's toml++ 3 on malformed ASCII values (`o = 0001-0@-uo 0,`: TOML_ASSERT_ASSUME in its
# value scanner, which GCC builds compile to nothing); the cases that were undefined behaviour
# in a GCC build too (non-ASCII text that toml++ tests as whitespace) are refused first by
# toml_check::refuse_unparseable. It runs as the test_fuzz_plant unit test instead.
for t in ${3:-candump asc blf dbc measured augtab checkpoint}; do
  echo "== fuzz_$t: building"
  len=4096
  case $t in
    measured) sources="$root/logger/src/diagnosis/measured.cpp $root/estimator/host/src/number_text.cpp"; extra="-lsqlite3" ;;
    augtab) sources=$estimator; extra="" ;;
    asc) sources="$root/logger/src/can/frame.cpp $root/logger/src/can/asc.cpp"; extra="" ;;
    blf) sources="$root/logger/src/can/frame.cpp $root/logger/src/can/blf.cpp"; extra="-lz" ;;
    checkpoint)
      sources="$dem $estimator"
      len=32768  # the seeds are real checkpoints of 5 and 19 kB
      extra="-I$root/dem_offline/include -I$root/dem_offline/src -DAUGER_FUZZ_SETUP_DIR=\"$here/setup\" -fopenmp -fno-math-errno -DTOML_HEADER_ONLY=0 -DTOML_SHARED_LIB=1 -ltomlplusplus -lz" ;;
    *) sources=$lib; extra="" ;;
  esac
  $CXX $flags "$here/fuzz_$t.cpp" $sources $extra -o "$out/fuzz_$t"
  rm -rf "$out/corpus_$t" "$out"/crash_"$t"-*
  mkdir -p "$out/corpus_$t"
  cp "$here/corpus/$t/"* "$out/corpus_$t/"
  echo "== fuzz_$t: running $seconds s"
  if ! (cd "$out" && "./fuzz_$t" -max_total_time="$seconds" -max_len=$len -artifact_prefix="crash_$t-" -print_final_stats=1 "corpus_$t" 2>&1 | tail -n 15); then
    status=1
  fi
  if ls "$out"/crash_"$t"-* >/dev/null 2>&1; then
    echo "fuzz_$t: crash inputs in $out"
    status=1
  fi
done
exit $status
