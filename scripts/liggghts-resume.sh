#!/usr/bin/env bash
# Resumes a stopped LIGGGHTS 3.8 run of a deck that `auger-dem export liggghts` wrote
# (DIR/in.auger, particles.data, w*.stl; scripts/crosscheck.sh runs them). On SIGTERM or SIGINT
# LIGGGHTS writes DIR/restart_forced_liggghts_STEP.data at the next step and quits (with
# status 0). This script takes the newest such restart and writes DIR/in.resume: in.auger with
#   read_data FILE            -> read_restart restart_forced_liggghts_STEP.data
#   reset_timestep S0         -> dropped (the restart holds the step)
#   `time` in a variable      -> (S0*dt+(step-S0)*dt): the restart does not hold the elapsed
#                                time (Update::atime), so `time` would start again from 0
#   fix ... print ... file F  -> append F, title none (the series goes on)
#   run N                     -> run S0+N upto (ends at the original deck's last step)
# and every other line as it is: LIGGGHTS keeps no fix or pair style across read_restart, only
# the state of the fixes that are declared again with the same ID and style (the meshes' nodes,
# so the screw's turned position, move/mesh's time, and the pair, mesh and wall contact
# histories). It cuts DIR/series.csv back to the rows of the steps up to STEP (the rows the
# resumed run would write again; the series as it was is kept as series.csv.stopped), runs
# LIGGGHTS on in.resume in DIR (log log.resume, screen output screen.resume.txt) and checks
# that the series is complete. Stopped again, the run leaves a newer restart: run this again.
# Not bit for bit: the resumed run's series equals a straight run's in its statistics only
# (tests/validation/liggghts_resume.sh). The run's setup evaluates the restart step's forces
# again, with the full-step velocities (a running step uses the half-step ones), the screw's
# surface velocity zero (move/mesh sets it in its first step) and the pair contact history of
# the step before (the restart holds what the last neighbour build copied); and the signal's
# extra neighbour build changes the order of the sums from the restart step on.
# LIGGGHTS names the binary (default: liggghts); --write-only writes in.resume and stops.
# Exit status: 0 the series is complete, 3 the resumed run was stopped again, 1 an error.
# Usage: scripts/liggghts-resume.sh [--write-only] DIR
set -euo pipefail
write_only=""
while [ $# -gt 0 ]; do
  case $1 in
    --write-only) write_only=1; shift ;;
    -h|--help) sed -n '2,27p' "$0"; exit 0 ;;
    -*) echo "liggghts-resume: unknown option $1" >&2; exit 2 ;;
    *) break ;;
  esac
done
[ $# -eq 1 ] || { echo "usage: liggghts-resume.sh [--write-only] DIR" >&2; exit 2; }
dir=$1
liggghts=${LIGGGHTS:-liggghts}
die() { echo "liggghts-resume: $*" >&2; exit 1; }
[ -f "$dir/in.auger" ] || die "$dir/in.auger not found"
[ -f "$dir/series.csv" ] || die "$dir/series.csv not found"

# The newest forced restart (the largest STEP).
restart=$(cd "$dir" && ls restart_forced_liggghts_*.data 2>/dev/null |
          sed -n 's/^restart_forced_liggghts_\([0-9][0-9]*\)\.data$/\1 &/p' | sort -n | tail -n 1 | cut -d' ' -f2)
[ -n "$restart" ] || die "no restart_forced_liggghts_STEP.data in $dir"
step=${restart#restart_forced_liggghts_}
step=${step%.data}

# What the deck says: its start step, run length, print interval and series file.
read -r s0 nrun nevery sfile < <(awk '
  $1 == "timestep" { dt_seen = 1 }
  $1 == "reset_timestep" { if (!dt_seen) { print "reset_timestep before timestep" > "/dev/stderr"; exit 1 } s0 = $2 }
  $1 == "run" { ++runs; n = $2 }
  $1 == "fix" && $4 == "print" { ++prints; ev = $5; for (i = 6; i < NF; ++i) if ($i == "file" || $i == "append") f = $(i + 1) }
  END { if (runs != 1 || prints != 1 || f == "") { print "need one run and one fix print with a file" > "/dev/stderr"; exit 1 }
        print s0 + 0, n, ev, f }' "$dir/in.auger") || die "$dir/in.auger: not a deck this script knows"
[ "$sfile" = series.csv ] || die "the deck prints to $sfile, not series.csv"
total=$((s0 + nrun))
[ "$step" -lt "$total" ] || die "$restart is at step $step, the deck ends at $total: nothing to resume"
[ "$step" -gt "$s0" ] || die "$restart is at step $step, not after the deck's start $s0"
if [ "$s0" = 0 ]; then now='(step*dt)'; else now="($s0*dt+(step-$s0)*dt)"; fi

# DIR/in.resume.
{
  echo "# Resumed from $restart (step $step) by scripts/liggghts-resume.sh; the deck is in.auger"
  awk -v restart="$restart" -v total="$total" -v now="$now" '
    $1 == "read_data" { print "read_restart " restart; next }
    $1 == "reset_timestep" { next }
    $1 == "run" { print "run " total " upto"; next }
    $1 == "variable" && $3 == "equal" {
      # `time` as a word (not part of a name such as v_time or atime)
      out = ""; s = $0
      while (match(s, /time/)) {
        pre = substr(s, RSTART - 1, 1); post = substr(s, RSTART + 4, 1)
        word = (RSTART == 1 || pre !~ /[A-Za-z0-9_]/) && post !~ /[A-Za-z0-9_]/
        out = out substr(s, 1, RSTART - 1) (word ? now : "time"); s = substr(s, RSTART + 4)
      }
      print out s; next
    }
    $1 == "fix" && $4 == "print" {
      sub(/ file series\.csv/, " append series.csv")
      if (!sub(/ title "[^"]*"/, " title none")) if (!sub(/ title [^ ]+/, " title none")) $0 = $0 " title none"
      print; next
    }
    { print }' "$dir/in.auger"
} >"$dir/in.resume"
echo "liggghts-resume: wrote $dir/in.resume (from step $step of $s0..$total)"
[ -z "$write_only" ] || exit 0

# Cut the series back to the rows of steps s0 < k*nevery <= step (fix print writes on the steps
# that are multiples of its interval, after the step; the restart is written after that).
keep=$((step / nevery - s0 / nevery))
rows=$(grep -c '^[-+0-9.]' "$dir/series.csv" || true)
[ "$rows" -ge "$keep" ] || die "series.csv has $rows rows, fewer than the $keep up to step $step"
if [ ! -f "$dir/series.csv.stopped" ]; then cp "$dir/series.csv" "$dir/series.csv.stopped"; fi
awk -v keep="$keep" '/^[-+0-9.]/ { if (++n > keep) exit } { print }' "$dir/series.csv" >"$dir/series.csv.tmp"
mv "$dir/series.csv.tmp" "$dir/series.csv"
echo "liggghts-resume: series.csv cut back to $keep rows (of $rows); running LIGGGHTS from step $step to $total"

command -v "$liggghts" >/dev/null || die "'$liggghts' not found (Debian package liggghts; scripts/install-deps.sh)"
(cd "$dir" && OMP_NUM_THREADS=1 "$liggghts" -in in.resume -log log.resume >screen.resume.txt 2>&1) ||
  die "LIGGGHTS failed: $(tail -n 3 "$dir/screen.resume.txt")"

# LIGGGHTS quits with status 0 on SIGTERM too: a newer restart means it was stopped again.
newest=$(cd "$dir" && ls restart_forced_liggghts_*.data | sed 's/^restart_forced_liggghts_\([0-9]*\)\.data$/\1/' | sort -n | tail -n 1)
if [ "$newest" -gt "$step" ]; then
  echo "liggghts-resume: stopped again at step $newest; run scripts/liggghts-resume.sh $dir again" >&2
  exit 3
fi
want=$((total / nevery - s0 / nevery))
rows=$(grep -c '^[-+0-9.]' "$dir/series.csv" || true)
[ "$rows" = "$want" ] || die "series.csv has $rows rows after the resumed run, not $want (log $dir/log.resume)"
echo "liggghts-resume: done, series.csv complete ($rows rows to step $total)"
