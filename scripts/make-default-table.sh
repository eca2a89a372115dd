#!/usr/bin/env bash
# Makes tables/default.augtab (and its CSV) from the paper's corrected basic method
# (psi 0.9, c0 5.5, cement 1050 kg/m3, L 4 m), which its experiment and DEM agreed with.
# It stands in as the shipped default until the DEM tables exist; its metadata says so.
# Usage: scripts/make-default-table.sh [path/to/auger]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
auger=${1:-$root/build/apps/auger}
"$auger" theory --method basic --psi 0.9 --c0 5.5 --rho 1050 --L 4 \
  --D 150,160,200 --d 60,70 --s 75,100,150,200 --n 20:80:5 -o "$root/tables/default.csv" >/dev/null
"$auger" table convert "$root/tables/default.csv" "$root/tables/default.augtab"
