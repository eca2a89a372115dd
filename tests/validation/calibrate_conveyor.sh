#!/usr/bin/env bash
# auger-dem calibrate-conveyor end to end on the short cross-check's section (small_tube.toml,
# about 3 s a run): three points of the search, each a real run, then the same command again,
# which must make no run (every one is in the journal) and print the same result.
# Usage: calibrate_conveyor.sh AUGER_DEM WORK_DIR
set -euo pipefail
dem=$(cd "$(dirname "$1")" && pwd)/$(basename "$1") work=$2
root=$(cd "$(dirname "$0")/../.." && pwd)
rm -rf "$work" && mkdir -p "$work" && cd "$work"
cat >calib.toml <<TOML
[calibration]
scenario = "$root/dem_offline/scenarios/crosscheck/small_tube.toml"
L_m = 4
tolerance = 0.05
budget = 3
threads = 1

[[parameter]]
key = "wall_friction"
min = 0.1
max = 0.7
start = 0.4

[[target]]
speed_rpm = 50
Q_tph = 0.3
P_kW = 0.02
TOML
"$dem" calibrate-conveyor calib.toml --json calib.json >first.txt 2>first.log ||
  { echo "FAIL: calibrate-conveyor:"; tail -n 5 first.log; exit 1; }
cat first.txt
runs=$(grep -c "^calibration run:" first.log)
[ "$runs" = 3 ] || { echo "FAIL: $runs runs for a budget of 3 points at one speed"; exit 1; }
[ "$(wc -l <calib.journal.csv)" = 4 ] || { echo "FAIL: the journal holds $(wc -l <calib.journal.csv) lines, not a header and 3 runs"; exit 1; }
grep -q '^best: wall_friction ' first.txt || { echo "FAIL: no best point"; exit 1; }
grep -q '"points"' calib.json || { echo "FAIL: no points in the JSON"; exit 1; }
"$dem" calibrate-conveyor calib.toml >second.txt 2>second.log || { echo "FAIL: second run:"; tail -n 5 second.log; exit 1; }
if grep -q "^calibration run:" second.log; then echo "FAIL: the second command ran again what its journal holds"; exit 1; fi
diff first.txt second.txt || { echo "FAIL: the resumed calibration prints another result"; exit 1; }
echo "calibrate_conveyor: 3 runs, journaled; the second command made none and printed the same"
