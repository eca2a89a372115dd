#!/usr/bin/env bash
# A run split in two goes on bit for bit: the periodic section of the short cross-check
# (small_tube.toml) straight through, and stopped part way (--stop-at-s, then SIGTERM as a
# session's end sends it) with its checkpoint and restarted, must give the same time series,
# fill profile, velocity field and results.
# Usage: stop_restart.sh AUGER_DEM WORK_DIR
set -euo pipefail
dem=$(cd "$(dirname "$1")" && pwd)/$(basename "$1") work=$2
root=$(cd "$(dirname "$0")/../.." && pwd)
scen=$root/dem_offline/scenarios/crosscheck/small_tube.toml
rm -rf "$work" && mkdir -p "$work" && cd "$work"
"$dem" run "$scen" --csv straight.csv >straight.txt 2>straight.log

same_as_straight() {  # PREFIX RESULT: the series, profiles and result lines equal the straight run's
  cmp straight.csv "$1.csv" || { echo "FAIL ($1): the restarted series differs from the straight one"; exit 1; }
  for f in fill velocity; do
    cmp <(grep -v '^#' "straight_$f.csv") <(grep -v '^#' "$1_$f.csv") || { echo "FAIL ($1): the $f files differ"; exit 1; }
  done
  strip() { grep -v -e '^wrote ' "$1" | sed 's/wall [0-9.]* s, //'; }
  diff <(strip straight.txt) <(strip "$2") || { echo "FAIL ($1): the results differ"; exit 1; }
}

# In the measured window, part way through a block (blocks of 0.05 s from the pour's end).
rc=0
"$dem" run "$scen" --csv at.csv --checkpoint at.ckpt --stop-at-s 0.43 >at.txt 2>at.log || rc=$?
[ "$rc" = 3 ] || { echo "FAIL: --stop-at-s exited $rc, not 3:"; tail -n 3 at.log; exit 1; }
grep -q "stopped on request at t = 0.43.* checkpoint at.ckpt written" at.log || { echo "FAIL: no stop message"; tail -n 3 at.log; exit 1; }
echo "stopped at 0.43 s with $(($(grep -vc '^#' at.csv) - 1)) rows of series"
# A run killed after its last checkpoint leaves rows that the restart writes again.
echo "0.45,measure,1,3.6,0.1,1,0,0,0" >>at.csv
"$dem" run "$scen" --csv at.csv --restart at.ckpt >at2.txt 2>at2.log || { echo "FAIL: restart:"; tail -n 3 at2.log; exit 1; }
same_as_straight at at2.txt

# SIGTERM; a machine that finishes before the signal gets a shorter wait.
stopped=""
for wait_s in 2 1 0.5 0.25; do
  rc=0
  timeout --preserve-status -s TERM "$wait_s" "$dem" run "$scen" --csv sig.csv --checkpoint sig.ckpt >sig.txt 2>sig.log || rc=$?
  if [ "$rc" = 3 ]; then stopped=$wait_s; break; fi
  [ "$rc" = 0 ] || { echo "FAIL: the signalled run exited $rc, not 3:"; tail -n 3 sig.log; exit 1; }
done
[ -n "$stopped" ] || { echo "FAIL: every run ended before the signal"; exit 1; }
grep -q "checkpoint sig.ckpt written" sig.log || { echo "FAIL: no checkpoint message"; tail -n 3 sig.log; exit 1; }
echo "SIGTERM after $stopped s: $(tail -n 1 sig.log)"
"$dem" run "$scen" --csv sig.csv --restart sig.ckpt >sig2.txt 2>sig2.log || { echo "FAIL: restart:"; tail -n 3 sig2.log; exit 1; }
same_as_straight sig sig2.txt

# REF-160's runner too (a few hundred steps of its 19,076 spheres), with a row after the checkpoint.
ref=$root/dem_offline/scenarios/ref160.toml
short=(--warmup-s 0.004 --measure-s 0.008 --threads 1)
"$dem" run "$ref" "${short[@]}" --csv ref_straight.csv >ref_straight.txt 2>ref_straight.log
rc=0
"$dem" run "$ref" "${short[@]}" --csv ref_part.csv --checkpoint ref.ckpt --stop-at-s 0.007 >/dev/null 2>ref_part.log || rc=$?
[ "$rc" = 3 ] || { echo "FAIL: REF-160 --stop-at-s exited $rc, not 3:"; tail -n 3 ref_part.log; exit 1; }
echo "0.0075,measure,1,3.6,0.1,0,1,0,0,0,0,0,0" >>ref_part.csv
"$dem" run "$ref" "${short[@]}" --csv ref_part.csv --restart ref.ckpt >ref_part.txt 2>ref_part2.log ||
  { echo "FAIL: REF-160 restart:"; tail -n 3 ref_part2.log; exit 1; }
cmp ref_straight.csv ref_part.csv || { echo "FAIL: REF-160's restarted series differs from the straight one"; exit 1; }
diff <(grep -e '^Q' -e '^torque' -e '^power' ref_straight.txt) <(grep -e '^Q' -e '^torque' -e '^power' ref_part.txt) ||
  { echo "FAIL: REF-160's results differ"; exit 1; }
echo "stop_restart: every restarted run equals the straight one"
