#!/usr/bin/env bash
# REF-160 held to an independent figure: LIGGGHTS 3.8's torque and flow on the shared case
# (docs/study/crosscheck/results.json: 2.4 s measured after 1.0 s). auger-dem runs the case as
# LIGGGHTS's deck does (its mesh rule, ref160_per_facet.toml; docs/study/crosscheck.md) for one
# revolution after the same warm-up. Each of Q and torque must agree within 5 % (the controlled
# runs agreed within 3 %) plus two combined standard errors. About 10 CPU minutes: labelled long,
# left out of CI (ctest -L long runs it).
# Usage: reference_figure.sh AUGER_DEM WORK_DIR
set -euo pipefail
dem=$1 work=$2
root=$(cd "$(dirname "$0")/../.." && pwd)
reference=$root/docs/study/crosscheck/results.json
rm -rf "$work"
mkdir -p "$work"
"$dem" run "$root/dem_offline/scenarios/crosscheck/ref160_per_facet.toml" --measure-s 1.2 --threads 2 \
  --csv "$work/series.csv" >"$work/summary.txt"
"$dem" series "$work/series.csv" --from-s 1.0 --block-s 0.1 --batches 4 --json >"$work/stats.json"
check() {  # our column, its factor to the reference's unit, reference key, label
  jq -n --slurpfile a "$work/stats.json" --slurpfile r "$reference" --arg c "$1" --argjson k "$2" --arg key "$3" '
    ($a[0].columns[$c]) as $x | ($r[0][] | select(.case == "ref160" and .code == "liggghts")) as $l |
    ($x.mean * $k) as $ours | ($x.se * $k) as $ours_se | $l[$key] as $ref | $l[$key | sub("_(?<u>[A-Za-z]+)$"; "_se_\(.u)")] as $ref_se |
    ((($ours_se * $ours_se) + ($ref_se * $ref_se)) | sqrt) as $se |
    {quantity: $key, auger_dem: $ours, auger_dem_se: $ours_se, liggghts: $ref, liggghts_se: $ref_se,
     ok: ((($ours - $ref) | fabs) <= 0.05 * $ref + 2 * $se)}' | tee /dev/stderr | jq -e .ok >/dev/null ||
    { echo "FAIL: REF-160 $4 differs from LIGGGHTS's figure by more than 5 % plus 2 standard errors"; exit 1; }
}
check Q_kg_s 3.6 Q_tph flow
check torque_N_m 1 torque_Nm "screw torque"
echo "reference_figure: REF-160 flow and torque agree with LIGGGHTS 3.8's figure"
