#!/usr/bin/env bash
# Runs cross-code cases in auger-dem and in LIGGGHTS 3.8 from one start state and prints them
# side by side with ratios (docs/study/crosscheck.md). A case is a scenario in
# dem_offline/scenarios/crosscheck/CASE.toml; `auger-dem export liggghts` writes the same case
# as a LIGGGHTS deck, both codes run it for the same simulated time, and `auger-dem series`
# reads both time series through one rule (window from the end of the warm-up, block means,
# batch-mean standard errors, a drift test of the window's halves).
# A finished run is kept (DIR/CASE/{auger,liggghts}/done) and not run again: a stopped
# cross-check resumes with the runs it has not finished, auger-dem's from their checkpoints,
# LIGGGHTS's from its forced restart (scripts/liggghts-resume.sh). Hours of CPU time for the
# REF-160 cases: run by hand, not in CI (CI runs tests/validation/crosscheck_small.sh).
# AUGER_DEM and LIGGGHTS name the binaries (default: build/apps/auger-dem, liggghts).
# The code auger_per_facet (in --codes) runs auger-dem with LIGGGHTS's mesh contact rule
# (--mesh-contacts per_facet): the controlled run that shows that rule's share; its rows go to
# --controlled FILE, auger's and liggghts's to --results FILE.
# Usage: scripts/crosscheck.sh [--work DIR] [--results FILE] [--controlled FILE] [--block-s S]
#                              [--batches N] [--codes auger,liggghts,auger_per_facet] CASE[@RPM]...
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
dem=${AUGER_DEM:-$root/build/apps/auger-dem}
work=$root/build/crosscheck
results=""
controlled=""
block_s=0.1
batches=8
codes=auger,liggghts
while [ $# -gt 0 ]; do
  case $1 in
    --work) work=$2; shift 2 ;;
    --results) results=$2; shift 2 ;;
    --controlled) controlled=$2; shift 2 ;;
    --block-s) block_s=$2; shift 2 ;;
    --batches) batches=$2; shift 2 ;;
    --codes) codes=$2; shift 2 ;;
    -h|--help) sed -n '2,17p' "$0"; exit 0 ;;
    -*) echo "crosscheck: unknown option $1" >&2; exit 2 ;;
    *) break ;;
  esac
done
[ $# -ge 1 ] || { echo "crosscheck: name at least one case (dem_offline/scenarios/crosscheck/*.toml)" >&2; exit 2; }
[ -x "$dem" ] || { echo "crosscheck: build first (cmake -S . -B build && cmake --build build)" >&2; exit 1; }
liggghts=${LIGGGHTS:-liggghts}
command -v jq >/dev/null || { echo "crosscheck: jq is needed (scripts/install-deps.sh)" >&2; exit 1; }
if [[ $codes == *liggghts* ]] && ! command -v "$liggghts" >/dev/null; then
  echo "crosscheck: '$liggghts' not found (Debian package liggghts; scripts/install-deps.sh)" >&2; exit 1
fi

# Particle-steps per second of a finished run.
liggghts_speed() {  # "Loop time of T on P procs for S steps with N atoms"
  awk '/^Loop time of/ { t = $4; s = $9; n = $12 } END { if (t > 0) printf "%.0f", s * n / t; else print 0 }' "$1"
}
auger_speed() {  # "... M particle-steps/s" (ref160) or particles, steps and wall (conveyor kinds)
  awk '/M particle-steps\/s$/ { for (i = 1; i <= NF; ++i) if ($i == "M") v = $(i - 1) * 1e6 }
       /^particles .* steps .* wall/ { gsub(",", ""); p = $2; s = $4; w = $6 }
       END { if (v > 0) printf "%.0f", v; else if (w > 0) printf "%.0f", p * s / w; else print 0 }' "$1"
}

# DIR/series.png: both codes' torque and flow over time, the window marked.
plot_series() {
  local dir=$1 name=$2 from=$3 plots_t=() plots_q=() code file ct cq ci
  command -v gnuplot >/dev/null || return 0
  for code in auger liggghts auger_per_facet; do
    file=$dir/$code/series.csv
    [ -f "$dir/$code/done" ] || continue
    # Column numbers from the header (the first line that is not a comment).
    read -r ct cq < <(awk -F, '!/^#/ { for (i = 1; i <= NF; ++i) { if ($i == "torque_N_m") t = i; if ($i == "Q_kg_s") q = i }
                                      print t, q; exit }' "$file")
    case $code in auger) ci=1 ;; liggghts) ci=2 ;; *) ci=3 ;; esac
    plots_t+=("'$file' every ::1 using 1:$ct with lines lc $ci title '$code'")
    plots_q+=("'$file' every ::1 using 1:(\$$cq*3.6) with lines lc $ci title '$code'")
  done
  [ ${#plots_t[@]} -gt 0 ] || return 0
  local pt pq
  pt=$(IFS=,; echo "${plots_t[*]}")
  pq=$(IFS=,; echo "${plots_q[*]}")
  gnuplot <<GP 2>/dev/null || true
set terminal pngcairo size 900,640 font ",10"
set output '$dir/series.png'
set datafile separator ','
set termoption noenhanced
set multiplot layout 2,1 title '$name: auger-dem and LIGGGHTS 3.8 from one start state'
set ylabel 'torque on the screw, N m'
set arrow from $from, graph 0 to $from, graph 1 nohead dt 2
plot $pt
set ylabel 'Q, t/h'
set xlabel 'simulated time, s'
plot $pq
unset multiplot
GP
}

entries=()
controlled_entries=()
for name in "$@"; do
  # CASE@RPM runs the case at another speed; below 50 rpm the window grows to two revolutions.
  case_name=${name%@*}
  rpm_opt=()
  if [ "$case_name" != "$name" ]; then
    rpm_opt=(--speed-rpm "${name#*@}")
    awk -v n="${name#*@}" 'BEGIN { exit !(n < 50) }' &&
      rpm_opt+=(--measure-s "$(awk -v n="${name#*@}" 'BEGIN { printf "%.3f", 120 / n }')")
  fi
  scen=$root/dem_offline/scenarios/crosscheck/$case_name.toml
  [ -f "$scen" ] || { echo "crosscheck: no case $scen" >&2; exit 2; }
  dir=$work/$name
  mkdir -p "$dir/auger"
  # The export is cheap (a pour at most) and fixes the start time both series are read from.
  if [ ! -f "$dir/liggghts/case.json" ]; then
    "$dem" export liggghts "$scen" "${rpm_opt[@]}" -o "$dir/liggghts" >"$dir/export.txt" 2>"$dir/export.log" ||
      { echo "crosscheck: export failed on $name: $(tail -n 2 "$dir/export.log")" >&2; exit 1; }
  fi
  info=$dir/liggghts/case.json
  from=$(jq -r '.start_s + .warmup_s' "$info")
  rpm=$(jq -r .n_rpm "$info")
  length=$(jq -r .section_length_m "$info")
  if [[ $codes == *liggghts* ]] && [ ! -f "$dir/liggghts/done" ]; then
    # Stopped by SIGTERM (a session's end), LIGGGHTS leaves a forced restart and quits with
    # status 0; scripts/liggghts-resume.sh goes on from it (equal in statistics, not bit for bit).
    if compgen -G "$dir/liggghts/restart_forced_liggghts_*.data" >/dev/null; then
      echo "== $name: LIGGGHTS from its last forced restart (log $dir/liggghts/log.resume)"
      rc=0
      LIGGGHTS=$liggghts "$root/scripts/liggghts-resume.sh" "$dir/liggghts" || rc=$?
      if [ "$rc" = 3 ]; then echo "crosscheck: $name stopped again; run the same command again to go on" >&2; exit 3; fi
      [ "$rc" = 0 ] || { echo "crosscheck: the LIGGGHTS resume failed on $name" >&2; exit 1; }
    else
      echo "== $name: LIGGGHTS ($(jq -r .particles "$info") particles, $(jq -r .steps "$info") steps; log $dir/liggghts/log.liggghts)"
      (cd "$dir/liggghts" && OMP_NUM_THREADS=1 "$liggghts" -in in.auger -log log.liggghts >screen.txt 2>&1) ||
        { echo "crosscheck: LIGGGHTS failed on $name: $(tail -n 3 "$dir/liggghts/screen.txt")" >&2; exit 1; }
      if compgen -G "$dir/liggghts/restart_forced_liggghts_*.data" >/dev/null; then
        echo "crosscheck: LIGGGHTS was stopped on $name; run the same command again to go on" >&2; exit 3
      fi
    fi
    touch "$dir/liggghts/done"
  fi
  for code in auger auger_per_facet; do
    [[ ,$codes, == *,$code,* ]] && [ ! -f "$dir/$code/done" ] || continue
    mkdir -p "$dir/$code"
    rule=(); [ "$code" = auger ] || rule=(--mesh-contacts per_facet)
    # A checkpoint every 0.5 s of simulated time: a stopped run (SIGTERM, a session's end)
    # goes on from its last one when the cross-check is started again.
    ck=$dir/$code/run.ckpt
    again=(--restart "$ck")
    [ -f "$ck" ] || { again=(); : >"$dir/$code/progress.log"; }
    echo "== $name: auger-dem ${rule[*]} ${again[*]} (log $dir/$code/progress.log)"
    # One thread, as LIGGGHTS runs on one rank.
    rc=0
    OMP_WAIT_POLICY=passive "$dem" run "$scen" "${rpm_opt[@]}" "${rule[@]}" --threads 1 --csv "$dir/$code/series.csv" \
      --checkpoint "$ck" --checkpoint-every-s 0.5 "${again[@]}" >"$dir/$code/summary.txt" 2>>"$dir/$code/progress.log" || rc=$?
    if [ "$rc" = 3 ]; then echo "crosscheck: $name stopped with a checkpoint; run the same command again to go on" >&2; exit 3; fi
    [ "$rc" = 0 ] || { echo "crosscheck: auger-dem failed on $name: $(tail -n 3 "$dir/$code/progress.log")" >&2; exit 1; }
    touch "$dir/$code/done"
  done
  printf '\n%s at %s rpm, window from t = %s s (simulated)\n' "$name" "$rpm" "$from"
  printf '%-16s %22s %24s %12s %32s %14s\n' code "Q t/h" "torque N m" "P kW (4 m)" "force on screw N (x y z)" "M p-steps/s"
  declare -A q qse tq tqse
  for code in auger liggghts auger_per_facet; do
    [ -f "$dir/$code/done" ] || continue
    "$dem" series "$dir/$code/series.csv" --from-s "$from" --block-s "$block_s" --batches "$batches" --json \
      >"$dir/$code/stats.json"
    s=$dir/$code/stats.json
    if [ "$code" != liggghts ]; then speed=$(auger_speed "$dir/$code/progress.log" | tail -n 1)
      [ "$speed" != 0 ] || speed=$(auger_speed "$dir/$code/summary.txt")
    else speed=$(liggghts_speed "$dir/liggghts/log.liggghts"); fi
    q[$code]=$(jq -r '.columns.Q_kg_s.mean * 3.6' "$s"); qse[$code]=$(jq -r '.columns.Q_kg_s.se * 3.6' "$s")
    tq[$code]=$(jq -r '.columns.torque_N_m.mean' "$s"); tqse[$code]=$(jq -r '.columns.torque_N_m.se' "$s")
    p=$(jq -r --argjson n "$rpm" --argjson L "$length" \
      '(.columns.torque_N_m.mean | fabs) * $n * 0.10471975511965977 * 4.0 / $L / 1000' "$s")
    force=$(jq -r '[.columns.Fx_N.mean, .columns.Fy_N.mean, .columns.Fz_N.mean] |
                   map(if . == null then "-" else (. * 10 | round / 10 | tostring) end) | join(" ")' "$s")
    printf '%-16s %12.4f +- %-7.4f %13.4f +- %-8.4f %12.4f %32s %14.3f\n' "$code" "${q[$code]}" "${qse[$code]}" \
      "${tq[$code]}" "${tqse[$code]}" "$p" "$force" "$(echo "$speed" | awk '{print $1 / 1e6}')"
    row=$(jq -c --arg case "$case_name" --arg code "$code" --argjson n "$rpm" --argjson p "$p" --argjson speed "$speed" \
      '{case: $case, code: $code, n_rpm: $n, Q_tph: (.columns.Q_kg_s.mean * 3.6), Q_se_tph: (.columns.Q_kg_s.se * 3.6),
        torque_Nm: .columns.torque_N_m.mean, torque_se_Nm: .columns.torque_N_m.se, P_kW_4m: $p,
        particle_steps_per_s: $speed, window_s: [.from_s, .to_s], drift_z_torque: .columns.torque_N_m.drift_z}' "$s")
    if [ "$code" = auger_per_facet ]; then controlled_entries+=("$row"); else entries+=("$row"); fi
  done
  plot_series "$dir" "$name" "$from"
  for code in auger auger_per_facet; do
    [ -n "${q[$code]:-}" ] && [ -n "${q[liggghts]:-}" ] || continue
    awk -v qa="${q[$code]}" -v ql="${q[liggghts]}" -v ta="${tq[$code]}" -v tl="${tq[liggghts]}" -v c="$code" \
      'BEGIN { printf "%-16s %22.3f %24.3f\n", "ratio L/" c, ql / qa, tl / ta }'
  done
  unset q qse tq tqse
done
# Rows replace those of the same case, code and speed in FILE; the others are kept.
merge_rows() {  # FILE ROW...
  local file=$1; shift
  mkdir -p "$(dirname "$file")"
  [ -f "$file" ] || echo '[]' >"$file"
  printf '%s\n' "$@" | jq -s --slurpfile old "$file" \
    '. as $new | ($old[0] | map(select(. as $o | $new | all(.case != $o.case or .code != $o.code or .n_rpm != $o.n_rpm)))) + $new' \
    >"$file.tmp"
  mv "$file.tmp" "$file"
  echo "results: $file"
}
[ -z "$results" ] || [ ${#entries[@]} -eq 0 ] || merge_rows "$results" "${entries[@]}"
[ -z "$controlled" ] || [ ${#controlled_entries[@]} -eq 0 ] || merge_rows "$controlled" "${controlled_entries[@]}"
