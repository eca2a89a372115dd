#!/usr/bin/env bash
# Speed of auger-dem against LIGGGHTS 3.8 on REF-160, side by side in one run: both start from
# the case's settled state with the screw turning at 50 rpm (auger-dem bench, and the deck that
# `auger-dem export liggghts` writes for the same case), take the same warm-up steps and then
# time the same steps; the runs alternate (auger, LIGGGHTS, auger, ...) so that a change in the
# machine's load falls on both. Prints particle-steps per second (medians), the ratios, and the
# scaling from one thread (rank) to two.
# LIGGGHTS is built from its public source unless --liggghts names a binary: the tarball of
# Debian's source package (--source FILE, or ../shared/third_party/ beside the project, or
# `apt-get source --download-only liggghts` where a deb-src entry exists), with its own
# src/MAKE/Makefile.mpi minus VTK (-O2 -funroll-loops), into build/liggghts-bench (kept).
# Usage: scripts/bench-vs-liggghts.sh [--liggghts BIN] [--source TARBALL] [--steps N]
#                                     [--warmup N] [--repeats N] [--threads 1,2]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
dem=${AUGER_DEM:-$root/build/apps/auger-dem}
work=$root/build/liggghts-bench
liggghts=""
source_tar=""
steps=3000
warmup=300
repeats=3
threads=1,2
while [ $# -gt 0 ]; do
  case $1 in
    --liggghts) liggghts=$2; shift 2 ;;
    --source) source_tar=$2; shift 2 ;;
    --steps) steps=$2; shift 2 ;;
    --warmup) warmup=$2; shift 2 ;;
    --repeats) repeats=$2; shift 2 ;;
    --threads) threads=$2; shift 2 ;;
    -h|--help) sed -n '2,13p' "$0"; exit 0 ;;
    *) echo "bench-vs-liggghts: unknown argument $1" >&2; exit 2 ;;
  esac
done
[ -x "$dem" ] || { echo "bench-vs-liggghts: build first (cmake -S . -B build -DCMAKE_BUILD_TYPE=Release && cmake --build build)" >&2; exit 1; }
command -v jq >/dev/null || { echo "bench-vs-liggghts: jq is needed (scripts/install-deps.sh)" >&2; exit 1; }
command -v mpirun >/dev/null || { echo "bench-vs-liggghts: mpirun is needed (Debian package openmpi-bin)" >&2; exit 1; }
mkdir -p "$work"

# LIGGGHTS from source: unpack, its MPI makefile without VTK, make.
build_liggghts() {
  local tar=$source_tar
  if [ -z "$tar" ]; then
    tar=$(ls "$root"/../shared/third_party/liggghts_*.orig.tar.* 2>/dev/null | head -1 || true)
  fi
  if [ -z "$tar" ]; then
    (cd "$work" && apt-get source --download-only liggghts >/dev/null 2>&1) || true
    tar=$(ls "$work"/liggghts_*.orig.tar.* 2>/dev/null | head -1 || true)
  fi
  [ -n "$tar" ] || { echo "bench-vs-liggghts: no LIGGGHTS source: give --source TARBALL or --liggghts BIN" >&2; exit 1; }
  echo "building LIGGGHTS from $(basename "$tar") in $work (minutes; kept for the next run)" >&2
  rm -rf "$work/src-tree"
  mkdir -p "$work/src-tree"
  tar -xf "$tar" -C "$work/src-tree" --strip-components=1
  local src=$work/src-tree/src
  # What a current g++ and a machine without VTK need: the mesh VTK dump includes VTK unguarded
  # (left out), and the code is C++98 (a pointer compared with 0, a cast of an rvalue stream).
  rm -f "$src/dump_mesh_vtk.cpp" "$src/dump_mesh_vtk.h"
  sed -i 's/->numneigh > 0)/->numneigh != 0)/' "$src/finish.cpp"
  sed -e 's/-DLAMMPS_VTK//' -e 's/^VTK_INC *=.*/VTK_INC =/' -e 's/^VTK_LIB *=.*/VTK_LIB =/' \
      -e 's/^CCFLAGS *=\(.*\)/CCFLAGS =\1 -std=gnu++98/' \
      "$src/MAKE/Makefile.mpi" > "$src/MAKE/Makefile.bench"
  (cd "$src" && make -j"$(nproc)" bench > "$work/build.log" 2>&1) ||
    { echo "bench-vs-liggghts: the LIGGGHTS build failed; see $work/build.log" >&2; exit 1; }
  cp "$src/lmp_bench" "$work/lmp_bench"
}
if [ -z "$liggghts" ]; then
  [ -x "$work/lmp_bench" ] || build_liggghts
  liggghts=$work/lmp_bench
fi

# The LIGGGHTS deck of REF-160 at 50 rpm: no series output; warm-up, then the timed steps.
deck=$work/deck
"$dem" export liggghts "$root/dem_offline/scenarios/ref160.toml" -o "$deck" --warmup-s 0 --measure-s 0.1 >/dev/null
sed -i -e '/^fix series /d' -e '/^thermo /d' -e '/^run /d' "$deck/in.auger"
printf 'thermo %s\nrun %s\nrun %s\n' "$steps" "$warmup" "$steps" >> "$deck/in.auger"
mpi_flags=()
[ "$(id -u)" = 0 ] && mpi_flags+=(--allow-run-as-root)

liggghts_rate() {  # the second "Loop time of T on P procs for S steps with N atoms": N S / T
  (cd "$deck" && mpirun "${mpi_flags[@]}" -np "$1" "$liggghts" -in in.auger -log none -echo none) |
    awk '/^Loop time of/ { n++; t = $4; s = $9; a = $12 } END { if (n >= 2 && t > 0) printf "%.0f\n", s * a / t; else exit 1 }'
}
auger_rate() {
  "$dem" bench --threads "$1" --repeats 1 --steps "$steps" --warmup "$warmup" --json | jq '.[0].particle_steps_per_s'
}
calc() { awk "BEGIN { print $1 }"; }
median() { sort -g | awk '{ v[NR] = $1 } END { print v[int((NR + 1) / 2)] }'; }

IFS=, read -r -a counts <<< "$threads"
declare -A a_runs l_runs
for rep in $(seq 1 "$repeats"); do
  for t in "${counts[@]}"; do
    a=$(auger_rate "$t")
    l=$(liggghts_rate "$t") || { echo "bench-vs-liggghts: LIGGGHTS on $t ranks failed" >&2; exit 1; }
    a_runs[$t]+="$a "
    l_runs[$t]+="$l "
    printf 'run %d, %d thread(s)/rank(s): auger-dem %.2f M, LIGGGHTS %.2f M particle-steps/s (load %s)\n' \
      "$rep" "$t" "$(calc "$a / 1e6")" "$(calc "$l / 1e6")" "$(cut -d' ' -f1 /proc/loadavg)" >&2
  done
done
echo "REF-160, 50 rpm, $steps steps timed after $warmup, medians of $repeats runs (particle-steps/s):"
declare -A a_med l_med
for t in "${counts[@]}"; do
  a_med[$t]=$(tr ' ' '\n' <<< "${a_runs[$t]}" | grep . | median)
  l_med[$t]=$(tr ' ' '\n' <<< "${l_runs[$t]}" | grep . | median)
  printf '  %d thread(s)/rank(s): auger-dem %.2f M, LIGGGHTS %.2f M, ratio %.2f\n' "$t" \
    "$(calc "${a_med[$t]} / 1e6")" "$(calc "${l_med[$t]} / 1e6")" "$(calc "${a_med[$t]} / ${l_med[$t]}")"
done
first=${counts[0]}
for t in "${counts[@]:1}"; do
  printf '  scaling %d -> %d: auger-dem %.2fx, LIGGGHTS %.2fx\n' "$first" "$t" \
    "$(calc "${a_med[$t]} / ${a_med[$first]}")" "$(calc "${l_med[$t]} / ${l_med[$first]}")"
done
