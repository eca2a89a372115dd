#!/usr/bin/env bash
# A stopped LIGGGHTS 3.8 run resumed by scripts/liggghts-resume.sh gives the series of a run
# straight through: the short cross-check's deck (small_tube.toml, as `auger-dem export
# liggghts` writes it) run once straight and once stopped with SIGTERM at about 40 % (LIGGGHTS
# writes restart_forced_liggghts_STEP.data and quits), a row appended after the restart's step
# as a run killed later leaves it, and resumed. LIGGGHTS does not go on bit for bit after
# read_restart (the forces of the restart step are evaluated again with the full-step
# velocities, the screw standing and the pair contact history one step old), so: the rows before
# the restart step and the time column must be identical, the row count the same, and the mean
# flow and screw torque of the second half within 2 standard errors plus TOL (relative, default
# 0.02) of the straight run's. Exit 77 (a skip) without LIGGGHTS. LIGGGHTS_RESUME names the
# resume script (default scripts/liggghts-resume.sh).
# Usage: liggghts_resume.sh AUGER_DEM WORK_DIR [TOL]
set -euo pipefail
dem=$(cd "$(dirname "$1")" && pwd)/$(basename "$1") work=$2 tol=${3:-0.02}
root=$(cd "$(dirname "$0")/../.." && pwd)
resume=${LIGGGHTS_RESUME:-$root/scripts/liggghts-resume.sh}
liggghts=${LIGGGHTS:-liggghts}
command -v "$liggghts" >/dev/null || { echo "SKIP: liggghts not installed"; exit 77; }
command -v jq >/dev/null || { echo "SKIP: jq not installed"; exit 77; }
rm -rf "$work" && mkdir -p "$work" && cd "$work"
"$dem" export liggghts "$root/dem_offline/scenarios/crosscheck/small_tube.toml" -o deck >export.txt 2>&1 ||
  { echo "FAIL: export:"; tail -n 3 export.txt; exit 1; }
cp -r deck straight && cp -r deck stopped
start=$(jq .start_s deck/case.json) end=$(jq '.start_s + .run_s' deck/case.json)
rows_total=$(($(awk '$1 == "run" { print $2 }' deck/in.auger) / 10))  # fix print every 10 steps
stop_rows=$((rows_total * 2 / 5))

# Both at once (two cores); the second one gets SIGTERM once it has printed 40 % of its rows.
(cd straight && OMP_NUM_THREADS=1 exec "$liggghts" -in in.auger -log log.liggghts >screen.txt 2>&1) &
straight_pid=$!
(cd stopped && OMP_NUM_THREADS=1 exec "$liggghts" -in in.auger -log log.liggghts >screen.txt 2>&1) &
stopped_pid=$!
rows() { if [ -f "$1" ]; then grep -c '^[-0-9.]' "$1" || true; else echo 0; fi; }
while kill -0 "$stopped_pid" 2>/dev/null && [ "$(rows stopped/series.csv)" -lt "$stop_rows" ]; do
  sleep 0.1
done
kill -TERM "$stopped_pid" 2>/dev/null || true
rc=0; wait "$stopped_pid" || rc=$?
[ "$rc" = 0 ] || { echo "FAIL: the stopped LIGGGHTS run exited $rc:"; tail -n 3 stopped/screen.txt; kill "$straight_pid" 2>/dev/null; exit 1; }
restart=$(cd stopped && ls restart_forced_liggghts_*.data 2>/dev/null | head -n 1)
[ -n "$restart" ] || { echo "FAIL: no restart_forced_liggghts_STEP.data after SIGTERM"; kill "$straight_pid" 2>/dev/null; exit 1; }
step=${restart#restart_forced_liggghts_} step=${step%.data}
echo "stopped by SIGTERM at step $step with $(rows stopped/series.csv) rows of series"
# A run killed after its restart (a second signal, or a resumed run stopped hard) leaves rows
# that the resumed run writes again.
tail -n 1 stopped/series.csv | awk -F, -v OFS=, '{ $1 = $1 + 0.001; print }' >>stopped/series.csv
rc=0; "$resume" stopped >resume.txt 2>&1 || rc=$?
[ "$rc" = 0 ] || { echo "FAIL: $resume exited $rc:"; tail -n 3 resume.txt; kill "$straight_pid" 2>/dev/null; exit 1; }
wait "$straight_pid" || { echo "FAIL: the straight LIGGGHTS run failed:"; tail -n 3 straight/screen.txt; exit 1; }

a=straight/series.csv b=stopped/series.csv
echo "rows: straight $(($(wc -l <$a) - 1)), resumed $(($(wc -l <$b) - 1)) (the deck prints $rows_total)"
[ "$(wc -l <$a)" = "$(wc -l <$b)" ] || { echo "FAIL: the resumed series has another number of rows than the straight one"; exit 1; }
cmp -s <(cut -d, -f1 $a) <(cut -d, -f1 $b) || { echo "FAIL: the time columns differ"; exit 1; }
# The header and the rows of the steps before the restart's: the signal forces a neighbour
# build on the restart step itself, so its row may differ in the last digits.
keep=$(((step - 1) / 10 + 1))
cmp -s <(head -n "$keep" $a) <(head -n "$keep" $b) || { echo "FAIL: the rows before the restart step differ"; exit 1; }
if cmp -s $a $b; then echo "the resumed series is bit for bit the straight one"
else
  first=$(cmp $a $b | awk '{ print $NF }' || true)
  echo "the series are identical in the $((keep - 1)) rows before the restart step and differ from line $first on (LIGGGHTS restarts are not bit for bit)"
fi

from=$(awk -v s="$start" -v e="$end" 'BEGIN { printf "%.6f", (s + e) / 2 }')
for f in straight stopped; do
  "$dem" series $f/series.csv --from-s "$from" --block-s 0.0375 --batches 4 --json >$f/stats.json
done
check() {  # column, label
  local out
  out=$(jq -n --slurpfile a straight/stats.json --slurpfile b stopped/stats.json --arg c "$1" --argjson tol "$tol" '
    ($a[0].columns[$c]) as $x | ($b[0].columns[$c]) as $y |
    (($y.mean - $x.mean) | fabs) as $d | ((($x.se * $x.se) + ($y.se * $y.se)) | sqrt) as $se |
    {column: $c, straight: $x.mean, straight_se: $x.se, resumed: $y.mean, resumed_se: $y.se,
     diff_in_se: ($d / $se), ok: ($d <= $tol * ($x.mean | fabs) + 2 * $se)}')
  echo "$out"
  jq -e .ok <<<"$out" >/dev/null ||
    { echo "FAIL: the resumed run's $2 differs from the straight run's by more than 2 standard errors plus $tol of it"; exit 1; }
}
echo "second half, t >= $from s (blocks of 0.0375 s, 4 batches):"
check Q_kg_s flow
check torque_N_m "screw torque"
echo "liggghts_resume: resumed at step $step; series complete, equal before the restart step, flow and torque agree within 2 se + $tol"
