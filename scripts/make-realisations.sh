#!/usr/bin/env bash
# Independent realisations of one conveyor scenario: the same case poured with other seeds
# ([pour] seed), each run to its steady state, then Q and P (4 m) of every seed side by side with
# their spread, against the batch-mean standard error each run reports. One run per core at a
# time; a run stopped by SIGTERM goes on from its checkpoint when the command is run again, and a
# finished run (DIR/seedK/done) is kept. The copies live in DIR/seedK, so the scenario must not
# name files by relative paths. Hours of CPU time at REF-160 scale: by hand.
# --speed-rpm N runs the scenario at another speed (its work folder NAME@N).
# Usage: scripts/make-realisations.sh [--work DIR] [--jobs N] [--speed-rpm N] SCENARIO.toml SEED...
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
dem=${AUGER_DEM:-$root/build/apps/auger-dem}
work=""
jobs=$(nproc)
speed=()
while [ $# -gt 0 ]; do
  case $1 in
    --work) work=$2; shift 2 ;;
    --jobs) jobs=$2; shift 2 ;;
    --speed-rpm) speed=(--speed-rpm "$2"); shift 2 ;;
    -h|--help) sed -n '2,9p' "$0"; exit 0 ;;
    -*) echo "make-realisations: unknown option $1" >&2; exit 2 ;;
    *) break ;;
  esac
done
[ $# -ge 2 ] || { echo "make-realisations: give a scenario and at least one seed" >&2; exit 2; }
scenario=$1; shift
[ -f "$scenario" ] || { echo "make-realisations: no scenario $scenario" >&2; exit 2; }
[ -x "$dem" ] || { echo "make-realisations: build first (cmake -S . -B build && cmake --build build)" >&2; exit 1; }
name=$(basename "$scenario" .toml)${speed[1]:+@${speed[1]}}
work=${work:-$root/build/study/realisations/$name}
mkdir -p "$work"

# The scenario with [pour] seed = K (the table's own key; added, or the [pour] table added).
with_seed() {
  awk -v k="$2" '
    /^\[/ { if (inpour && !done) { print "seed = " k; done = 1 } inpour = ($0 ~ /^\[pour\]/) }
    inpour && /^seed *=/ { next }
    { print }
    END { if (!done) { if (!inpour) print "\n[pour]"; print "seed = " k } }' "$1"
}

run_seed() {
  local seed=$1 dir=$work/seed$1
  mkdir -p "$dir"
  [ -f "$dir/done" ] && return 0
  with_seed "$scenario" "$seed" >"$dir/scenario.toml"
  local again=()
  [ -f "$dir/run.ckpt" ] && again=(--restart "$dir/run.ckpt")
  local rc=0
  OMP_WAIT_POLICY=passive "$dem" run "$dir/scenario.toml" "${speed[@]}" --threads 1 --csv "$dir/series.csv" \
    --checkpoint "$dir/run.ckpt" --checkpoint-every-s 0.5 "${again[@]}" >"$dir/summary.txt" 2>>"$dir/progress.log" || rc=$?
  if [ "$rc" = 3 ]; then echo "make-realisations: seed $seed stopped with a checkpoint; run the same command again" >&2; return 3; fi
  [ "$rc" = 0 ] || { echo "make-realisations: seed $seed failed: $(tail -n 2 "$dir/progress.log")" >&2; return 1; }
  touch "$dir/done"
}

echo "== $name: seeds $* ($jobs at a time; logs in $work/seedK/progress.log)"
pids=()
status=0
for seed in "$@"; do
  run_seed "$seed" &
  pids+=($!)
  if [ ${#pids[@]} -ge "$jobs" ]; then wait "${pids[0]}" || status=$?; pids=("${pids[@]:1}"); fi
done
for p in "${pids[@]}"; do wait "$p" || status=$?; done
[ "$status" = 0 ] || exit "$status"

# Q (t/h) and P (kW at 4 m) of each seed, then their mean, spread and the mean reported error.
# P at 4 m from the section's power: "power = W +- se W" and "... over L m of screw".
printf '%-6s %18s %22s\n' seed "Q t/h" "P kW (4 m)"
for seed in "$@"; do
  awk -v s="$seed" '/^Q = / { q = $3; qs = $5 } /^torque = / { w = $10; ws = $12 }
                    /^power per length/ { len = $7 }
                    END { printf "%-6s %10.4f +- %.4f %12.4f +- %.4f\n", s, q, qs, w / len * 4e-3, ws / len * 4e-3 }' \
    "$work/seed$seed/summary.txt"
done | tee "$work/realisations.txt"
awk '{ n++; q[n] = $2; qs += $4; p[n] = $5; ps += $7 }
     END { if (n < 2) exit
           for (i = 1; i <= n; i++) { mq += q[i] / n; mp += p[i] / n }
           for (i = 1; i <= n; i++) { vq += (q[i] - mq) ^ 2 / (n - 1); vp += (p[i] - mp) ^ 2 / (n - 1) }
           printf "mean   %10.4f %25.4f\n", mq, mp
           printf "spread over %d seeds (standard deviation): Q %.4f t/h (%.1f %%), P %.4f kW (%.1f %%)\n",
                  n, sqrt(vq), 100 * sqrt(vq) / mq, sqrt(vp), 100 * sqrt(vp) / mp
           printf "standard error one run reports, mean over the seeds: Q %.4f t/h, P %.4f kW\n", qs / n, ps / n }' \
  "$work/realisations.txt"
