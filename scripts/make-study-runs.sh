#!/usr/bin/env bash
# Runs the study runs of docs/study/ref160.md: the controlled runs on REF-160
# (dem_offline/sweeps/study/ref160-*.toml, one change each against the baseline) and the
# particle-size runs at small pitch (size-*.toml), and puts their tables in docs/study/runs/.
# Each run is an `auger-dem sweep` with its journal in build/study/, so a stopped study resumes
# where it stopped. Runs AUGER_JOBS sweeps at a time (default: one per core). Hours of CPU time:
# run it by hand, not in CI.
# Usage: scripts/make-study-runs.sh [NAME ...]    (default: every ref160-* and size-* sweep)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bin=$root/build/apps
[ -x "$bin/auger-dem" ] && [ -x "$bin/auger" ] ||
  { echo "make-study-runs: build first (cmake -S . -B build && cmake --build build)" >&2; exit 1; }
names=("$@")
if [ ${#names[@]} -eq 0 ]; then
  for f in "$root"/dem_offline/sweeps/study/{ref160,size}-*.toml; do names+=("$(basename "$f" .toml)"); done
fi
jobs=${AUGER_JOBS:-$(nproc)}
work=$root/build/study
out=$root/docs/study/runs
mkdir -p "$work" "$out"
run_one() {
  local name=$1 spec=$root/dem_offline/sweeps/study/$1.toml
  [ -f "$spec" ] || { echo "make-study-runs: no study sweep $spec" >&2; return 1; }
  echo "== $name (log: $work/$name.log)"
  OMP_WAIT_POLICY=passive "$bin/auger-dem" sweep "$spec" -o "$work/$name.csv" >"$work/$name.out" 2>"$work/$name.log" ||
    { echo "== $name FAILED: $(tail -n 1 "$work/$name.log")" >&2; return 1; }
  cp "$work/$name.csv" "$out/$name.csv"
  echo "== $name done"
}
# A run that fails (its log says why) does not stop the others; the exit status reports it.
running=0 failed=0
for name in "${names[@]}"; do
  run_one "$name" &
  running=$((running + 1))
  if [ "$running" -ge "$jobs" ]; then wait -n || failed=$((failed + 1)); running=$((running - 1)); fi
done
while [ "$running" -gt 0 ]; do wait -n || failed=$((failed + 1)); running=$((running - 1)); done
# Every finished run in one table (docs/study/runs/summary.md), P for the sweep's L_m.
{
  echo "| run | D d s mm | n rpm | fill set | Q t/h | se | P kW | se | fill | simulated s |"
  echo "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"
  for f in "$out"/*.csv; do
    awk -F, -v run="$(basename "$f" .csv)" '
      /^#/ { next }
      !header { for (i = 1; i <= NF; ++i) col[$i] = i; header = 1; next }
      { fs = ("fill_set" in col) ? $col["fill_set"] : "-"
        printf "| %s | %s %s %s | %s | %s | %.3f | %.3f | %.4f | %.4f | %.3f | %.1f |\n", run, $col["D_mm"], $col["d_mm"],
               $col["s_mm"], $col["n_rpm"], fs, $col["Q_tph"], $col["Q_std_tph"], $col["P_kW"], $col["P_std_kW"],
               $col["fill"], $col["run_s"] }' "$f"
  done
} >"$out/summary.md"
echo "== summary: $out/summary.md"
[ "$failed" -eq 0 ] || { echo "make-study-runs: $failed run(s) failed; see their logs in $work" >&2; exit 1; }
