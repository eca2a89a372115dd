#!/usr/bin/env bash
# The short cross-check in CI: auger-dem and LIGGGHTS 3.8 on the same few hundred spheres in a
# small turning screw (dem_offline/scenarios/crosscheck/small_tube.toml), a fraction of a second
# from one exported state; the mean flow and screw torque of the two codes must agree within
# TOL (relative), beyond what their own standard errors allow. Exit 77 (a skip) without LIGGGHTS.
# Usage: crosscheck_small.sh AUGER_DEM WORK_DIR [TOL]
set -euo pipefail
dem=$1 work=$2 tol=${3:-0.15}
root=$(cd "$(dirname "$0")/../.." && pwd)
command -v "${LIGGGHTS:-liggghts}" >/dev/null || { echo "SKIP: liggghts not installed"; exit 77; }
rm -rf "$work"
AUGER_DEM=$dem "$root/scripts/crosscheck.sh" --work "$work" --block-s 0.05 --batches 4 small_tube
check() {  # column, label
  local a=$work/small_tube/auger/stats.json l=$work/small_tube/liggghts/stats.json
  jq -n --slurpfile a "$a" --slurpfile l "$l" --arg c "$1" --argjson tol "$tol" '
    ($a[0].columns[$c]) as $x | ($l[0].columns[$c]) as $y |
    (($y.mean - $x.mean) | fabs) as $d | ((($x.se * $x.se) + ($y.se * $y.se)) | sqrt) as $se |
    {column: $c, auger: $x.mean, liggghts: $y.mean, ratio: ($y.mean / $x.mean),
     ok: ($d <= $tol * ($x.mean | fabs) + 2 * $se)}' | tee /dev/stderr | jq -e .ok >/dev/null ||
    { echo "FAIL: $2 differs between the codes by more than $tol of auger-dem's plus 2 standard errors"; exit 1; }
}
check Q_kg_s flow
check torque_N_m "screw torque"
echo "crosscheck_small: flow and torque agree within $tol"
