#!/bin/sh
# Builds the libFuzzer targets of the parsers (candump, DBC, measured CSV) with
# clang++ and runs each briefly. The DEM scenario target runs as the test_fuzz_scenario unit test.
#   tests/fuzz/run.sh [seconds per target, default 20] [build folder, default build-fuzz]
# Exit status non-zero when a target crashes (the crashing input is left in the build folder).
set -eu
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
seconds=${1:-20}
out=${2:-$root/build-fuzz}
mkdir -p "$out"
CXX=${CXX_FUZZ:-clang++}
flags="-std=c++17 -O1 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined -I$root/logger/include -I$root/estimator/include"
lib="$root/logger/src/logger/frame.cpp $root/logger/src/logger/candump.cpp $root/logger/src/logger/dbc.cpp $root/logger/src/logger/decoder.cpp"
status=0
# The plant file's reader is not run here: libFuzzer (clang) still stops at assumptions inside
# Debian's toml++ 3 on malformed ASCII values (`o = 0001-0@-uo 0,`: TOML_ASSERT_ASSUME in its
# value scanner, which GCC builds compile to nothing); the cases that were undefined behaviour
# in a GCC build too (non-ASCII text that toml++ tests as whitespace) are refused first by
# toml_check::refuse_unparseable. It runs as the test_fuzz_plant unit test instead.
for t in candump dbc measured; do
  echo "== fuzz_$t: building"
  case $t in
    measured) sources="$root/logger/src/diagnosis/measured.cpp"; extra="-lsqlite3" ;;
    *) sources=$lib; extra="" ;;
  esac
  $CXX $flags "$here/fuzz_$t.cpp" $sources $extra -o "$out/fuzz_$t"
  rm -rf "$out/corpus_$t" "$out"/crash_"$t"-*
  mkdir -p "$out/corpus_$t"
  cp "$here/corpus/$t/"* "$out/corpus_$t/"
  echo "== fuzz_$t: running $seconds s"
  if ! (cd "$out" && "./fuzz_$t" -max_total_time="$seconds" -max_len=4096 -artifact_prefix="crash_$t-" -print_final_stats=1 "corpus_$t" 2>&1 | tail -n 15); then
    status=1
  fi
  if ls "$out"/crash_"$t"-* >/dev/null 2>&1; then
    echo "fuzz_$t: crash inputs in $out"
    status=1
  fi
done
exit $status
