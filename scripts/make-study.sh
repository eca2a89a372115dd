#!/usr/bin/env bash
# The paper reproduced on REF-160: our DEM table beside the paper's curve (its experiment, DEM
# and corrected basic method agree: psi 0.9, c0 5.5) and the basic and CEMA methods at the
# paper's typical and corrected coefficients; writes docs/study/ref160-vs-paper.{png,csv,txt}.
# Needs tables/ref160-periodic.augtab and tables/ref160-extended.augtab
# (scripts/make-tables.sh ref160-periodic ref160-extended) and a build.
# Usage: scripts/make-study.sh
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"  # paths in what is written are relative to the project
auger=build/apps/auger
out=docs/study
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$out"
geometry=(--rho 1050 --L 4 --D 160 --d 70 --s 75 --n 20:70:10)
"$auger" theory --method basic --psi 0.9 --c0 5.5 "${geometry[@]}" -o "$work/basic-corrected.csv" >/dev/null
"$auger" theory --method basic --psi 0.25 --c0 4.0 "${geometry[@]}" -o "$work/basic-typical.csv" >/dev/null
"$auger" theory --method cema --K 0.3 --Fm 1.4 --cema-power material "${geometry[@]}" -o "$work/cema-typical.csv" >/dev/null
"$auger" theory --method cema --K 1.0 --Fm 3.1 --cema-power material "${geometry[@]}" -o "$work/cema-corrected.csv" >/dev/null
"$auger" compare \
  "$work/basic-corrected.csv=paper: experiment = corrected basic (psi 0.9, c0 5.5)" \
  "tables/ref160-periodic.augtab=auger-dem: REF-160 periodic closed tube" \
  "tables/ref160-extended.augtab=auger-dem: extended (U-trough full, 10 mm gap, calibrated material)" \
  "$work/basic-typical.csv=basic, typical (psi 0.25, c0 4.0)" \
  "$work/cema-typical.csv=CEMA material power, typical (K 0.3, Fm 1.4)" \
  "$work/cema-corrected.csv=CEMA material power, corrected (K 1.0, Fm 3.1)" \
  --geometry 160,70,75 --n 20:70:10 --title "REF-160 (D 160, d 70, s 75 mm, L 4 m): DEM, paper and design methods" \
  --png "$out/ref160-vs-paper.png" --csv "$out/ref160-vs-paper.csv" | tee "$out/ref160-vs-paper.txt"
