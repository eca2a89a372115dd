#!/usr/bin/env bash
# The DEM model itself extended (docs/study/dem-diagnosis.md). The plant is a DEM hopper
# conveyor run through speed steps (dem_offline/scenarios/plant_hopper_D100.toml); its record is
# diagnosed against a table made from a periodic section of the same screw (what a table
# without the hopper predicts), then against a table made from the hopper scenario itself (the
# extended DEM model), on the same held-out last 30 % of the record. Writes everything to
# docs/study/dem-diagnosis/. The three DEM runs (about an hour of CPU time) go two at a time and
# keep their journals in build/study/, so a stopped study resumes; run it by hand, not in CI.
# Usage: scripts/make-diagnosis-study.sh
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"  # paths in what is written are relative to the project
bin=build/apps
[ -x "$bin/auger-dem" ] && [ -x "$bin/auger" ] ||
  { echo "make-diagnosis-study: build first (cmake -S . -B build && cmake --build build)" >&2; exit 1; }
work=build/study
out=docs/study/dem-diagnosis
mkdir -p "$work" "$out"
export OMP_WAIT_POLICY=passive

plant() {  # the record: skipped when a complete one is there
  if [ ! -s "$work/plant_hopper_D100_measured.csv" ] || [ ! -s "$work/plant.out" ]; then
    echo "== plant: hopper conveyor through its speed schedule (log: $work/plant.log)"
    (cd "$work" && "$root/$bin/auger-dem" run "$root/dem_offline/scenarios/plant_hopper_D100.toml" >plant.out 2>plant.log)
  fi
}
sweep() {
  echo "== $1 (log: $work/$1.log)"
  "$bin/auger-dem" sweep "dem_offline/sweeps/study/$1.toml" -o "$work/$1.csv" >"$work/$1.out" 2>"$work/$1.log"
}
plant &
p1=$!
sweep plant-periodic
sweep plant-hopper
wait "$p1"

cp "$work/plant_hopper_D100_measured.csv" "$out/plant-record.csv"
cp "$work/plant-periodic.csv" "$work/plant-hopper.csv" "$out/"
for f in series fill velocity; do cp "$work/plant_hopper_D100_$f.png" "$out/plant-$f.png"; done
common=(--measured "$out/plant-record.csv" --geometry 100,40,80)
echo "== diagnosis against the periodic table"
"$bin/auger" diagnose --table "$out/plant-periodic.csv" "${common[@]}" --json "$out/vs-periodic.json" \
  --report "$out/vs-periodic" --extended "$out/periodic-extended.csv" | tee "$out/vs-periodic.txt"
echo "== diagnosis against the hopper table"
"$bin/auger" diagnose --table "$out/plant-hopper.csv" "${common[@]}" --json "$out/vs-hopper.json" \
  --report "$out/vs-hopper" | tee "$out/vs-hopper.txt"
"$bin/auger" compare "$out/plant-periodic.csv=periodic section, trough full (no hopper)" \
  "$out/periodic-extended.csv=periodic + the effects the diagnosis named" \
  "$out/plant-hopper.csv=hopper scenario (the extended DEM model)" \
  --geometry 100,40,80 --n 20:80:10 --title "DEM plant (D 100, d 40, s 80 mm, hopper fed): the models" \
  --png "$out/models.png" --csv "$out/models.csv" >"$out/models.txt"
echo "== held-out last 30 % of the record (RMSE): model before -> after the named effects"
for m in periodic hopper; do
  jq -r --arg m "$m" 'def r(x; k): (x * k | round) / k;
    "\($m) table: cause \(.cause); Q \(r(.holdout.Q_rmse_before_tph; 1000)) -> \(r(.holdout.Q_rmse_after_tph; 1000)) t/h, P \(r(.holdout.P_rmse_before_kW * 1000; 1000)) -> \(r(.holdout.P_rmse_after_kW * 1000; 1000)) W"' \
    "$out/vs-$m.json"
done | tee "$out/summary.txt"
