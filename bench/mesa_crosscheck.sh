#!/usr/bin/env bash
# The budget model held against Mesa's Mali (bifrost_compiler) and Adreno (ir3_compiler)
# compilers (docs/budget.md, "Held against Mesa's Mali compiler"). On a fresh machine it first
# builds both tools from Debian's Mesa source (scripts/build-mesa-compilers, about 800 ninja
# steps, once). Writes bench/results/mesa_crosscheck.{json,md}, the plots
# bench/results/mesa_crosscheck_{fragment,vertex}.png, the paper reports with Mesa's figures
# beside the model's in bench/results/mesa_reports/, and regenerates the table the
# calibration test pins the model to (tests/budget/data/mesa_valhall.json).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
scripts/install-deps
tools=$(scripts/build-mesa-compilers | tail -1)
scripts/build
results=bench/results
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# A random set the model was never tuned on (the committed one is seed 7).
python3 bench/scale/generate_configs.py --count 200 --seed 11 --out "$tmp/fresh"
build/bin/mesa_crosscheck --tool "$tools/bifrost_compiler" --ir3 "$tools/ir3_compiler" \
  --fresh "$tmp/fresh" --results "$results" --write-table tests/budget/data/mesa_valhall.json

# One points file per GPU and set, for gnuplot.
for gpu in Mali-G78 Mali-G52; do
  for set in committed fresh; do
    awk -F'\t' -v g="$gpu" -v s="$set" '$1 == s && $2 == g' "$results/mesa_crosscheck_points.tsv" \
      >"$tmp/$gpu.$set.tsv"
  done
done
plot() {  # $1: fragment|vertex, $2 $3: the model's and Mesa's columns of the points file
  gnuplot <<GP
set terminal pngcairo size 1100,520 font ",10" noenhanced
set output "$results/mesa_crosscheck_$1.png"
set datafile separator "\t"
set multiplot layout 1,2 title "$1 cycles: the model against Mesa 22.3's bifrost_compiler (static totals)"
set xlabel "Mesa (cycles)"; set ylabel "model (cycles)"; set grid; set key top left
set logscale xy; set size square
set title "Mali-G78 (Valhall; the model at Valhall's peaks)"
plot "$tmp/Mali-G78.committed.tsv" using $3:$2 with points pt 7 ps 0.5 lc rgb "#1f77b4" title "committed set", \
     "$tmp/Mali-G78.fresh.tsv" using $3:$2 with points pt 6 ps 0.6 lc rgb "#d62728" title "fresh set", \
     x with lines lc rgb "#555555" title "model = Mesa"
set title "Mali-G52 (Bifrost; the model at the low-end profile)"
plot "$tmp/Mali-G52.committed.tsv" using $3:$2 with points pt 7 ps 0.5 lc rgb "#1f77b4" title "committed set", \
     "$tmp/Mali-G52.fresh.tsv" using $3:$2 with points pt 6 ps 0.6 lc rgb "#d62728" title "fresh set", \
     x with lines lc rgb "#555555" title "model = Mesa"
unset multiplot
GP
}
plot fragment 4 5
plot vertex 6 7

# The paper reports with Mesa's figures beside the model's (the verdicts stay the model's).
mkdir -p "$results/mesa_reports"
for style in advertisement education future scientific; do
  build/bin/jcfc compile "configs/$style.json" -o "$tmp/$style.bundle" --quiet --no-cache \
    --backend "mesa-valhall=$tools/bifrost_compiler" \
    --report "$results/mesa_reports/$style.report.md" >/dev/null
done
echo "mesa_crosscheck: $results/mesa_crosscheck.md"
