#!/usr/bin/env bash
# Makes the shipped DEM tables again from their sweep files (dem_offline/sweeps/NAME.toml ->
# tables/NAME.augtab and .csv), each case run to steady state. The cases are dealt out over
# one shard per core and the shards joined with `auger table merge`; a stopped run resumes
# where it stopped (the shards' journals are kept in build/sweeps/).
# Hours of CPU time: run it by hand, not in CI.
# Usage: scripts/make-tables.sh [NAME ...]    (default: every sweep file)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bin=$root/build/apps
[ -x "$bin/auger-dem" ] && [ -x "$bin/auger" ] ||
  { echo "make-tables: build first (cmake -S . -B build && cmake --build build)" >&2; exit 1; }
names=("$@")
if [ ${#names[@]} -eq 0 ]; then
  for f in "$root"/dem_offline/sweeps/*.toml; do names+=("$(basename "$f" .toml)"); done
fi
shards=${AUGER_SHARDS:-$(nproc)}
work=$root/build/sweeps
mkdir -p "$work"
for name in "${names[@]}"; do
  spec=$root/dem_offline/sweeps/$name.toml
  [ -f "$spec" ] || { echo "make-tables: no sweep file $spec" >&2; exit 1; }
  echo "== $name: $shards shards, logs in $work/$name.*.log"
  pids=()
  for ((i = 0; i < shards; i++)); do
    OMP_WAIT_POLICY=passive "$bin/auger-dem" sweep "$spec" --shard "$i/$shards" -o "$work/$name.s$i.csv" \
      >"$work/$name.s$i.out" 2>"$work/$name.s$i.log" &
    pids+=($!)
  done
  for p in "${pids[@]}"; do wait "$p"; done
  parts=()
  for ((i = 0; i < shards; i++)); do parts+=("$work/$name.s$i.csv"); done
  "$bin/auger" table merge "${parts[@]}" -o "$root/tables/$name.augtab"
  "$bin/auger" table convert "$root/tables/$name.augtab" "$root/tables/$name.csv"
  "$bin/auger" table info "$root/tables/$name.augtab"
done
