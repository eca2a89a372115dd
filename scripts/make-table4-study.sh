#!/usr/bin/env bash
# The paper's Table 4 constructions with the extended model: Q and P against speed for the six
# constructions (its Figs. 12-13), the Pareto front over its Table 5 limits (40-60 rpm, its
# Fig. 14) and the flow per power of each construction beside its Table 6; writes
# docs/study/table4/. Needs tables/paper-table4-cement.augtab
# (scripts/make-tables.sh paper-table4-cement) and a build.
# Usage: scripts/make-table4-study.sh
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"  # paths in what is written are relative to the project
auger=build/apps/auger
table=tables/paper-table4-cement
out=docs/study/table4
mkdir -p "$out"
"$auger" table plot "$table.augtab" --png "$out/figs12-13.png" \
  --title "Table 4 constructions, extended model (cement, U-trough full, L 4 m): Figs. 12-13"
"$auger" pareto --table "$table.augtab" --n-min 40 --n-max 60 --plot "$out/pareto.png" | tee "$out/pareto.txt"
"$auger" pareto --table "$table.augtab" --n-min 40 --n-max 60 --json >"$out/pareto.json"

# Table 6's "F1/F2" rises with D and s and its largest value is called the optimum: its values
# read as flow per power in t/h per W. Ours: the mean over 40, 50 and 60 rpm of each construction.
awk -F, '
  BEGIN {
    paper["150,100"] = 0.0071; paper["150,150"] = 0.0090; paper["150,200"] = 0.0093
    paper["200,100"] = 0.0106; paper["200,150"] = 0.0149; paper["200,200"] = 0.0183
  }
  /^#/ || $1 == "D_mm" { next }
  $4 == 40 || $4 == 50 || $4 == 60 { k = $1 "," $3; sum[k] += $5 / ($6 * 1000); cnt[k]++ }
  END {
    split("150,100 150,150 150,200 200,100 200,150 200,200", order, " ")
    for (i = 1; i <= 6; i++)
      if (!(order[i] in cnt)) { print "make-table4-study: no 40-60 rpm rows for D,s = " order[i] > "/dev/stderr"; exit 1 }
    base_p = paper["150,100"]; base_o = sum["150,100"] / cnt["150,100"]
    print "| construction | paper Table 6 | auger-dem, t/h per W (40-60 rpm) | paper / D150-s100 | auger-dem / D150-s100 |"
    print "| --- | --- | --- | --- | --- |"
    for (i = 1; i <= 6; i++) {
      k = order[i]
      split(k, ds, ",")
      o = sum[k] / cnt[k]
      printf "| D%s-d60-s%s | %.4f | %.4f | %.2f | %.2f |\n", ds[1], ds[2], paper[k], o, paper[k] / base_p, o / base_o
    }
  }' "$table.csv" | tee "$out/table6.md"
