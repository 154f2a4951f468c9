#!/usr/bin/env bash
# How much faster a second start links its programs with the glProgramBinary cache.
# Each start is a fresh jcf-render process building the programs of the four paper bundles
# (--stats prints the build time per bundle; their sum is one start). Conditions, interleaved
# in every round so that machine noise hits them alike:
#   cold        empty Mesa shader cache, empty program cache: an app's very first start
#   driver      Mesa's own disk cache warm, no program cache (what the driver gives for free)
#   binaries    program cache warm, Mesa's cache empty: glProgramBinary alone
#   both        both warm: an app's second start on a device that has a driver cache
# Writes bench/results/program_cache.json: medians over the rounds and ratios to cold.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
jcf_render=${JCF_RENDER:-$root/build/bin/jcf-render}
rounds=${ROUNDS:-9}
out=${OUT:-$root/bench/results/program_cache.json}
molecule=/usr/share/avogadro2/molecules/aromatics/anthracene.cml
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
bundles=()
for s in advertisement education scientific future; do bundles+=(--bundle "$root/generated/$s.bundle"); done

start() {  # MESA_CACHE_DIR [jcf-render args...] -> milliseconds to build all programs
  local mesa=$1
  shift
  MESA_SHADER_CACHE_DIR=$mesa "$jcf_render" --sheet "${bundles[@]}" --molecule "$molecule" \
    -o "$work/sheet.png" --size 32x24 --stats "$@" |
    sed -n 's/.* programs built in \([0-9.]*\) ms.*/\1/p' | awk '{s += $1} END {printf "%.3f", s}'
}

declare -A times
for ((r = 0; r < rounds; r++)); do
  rm -rf "$work/mesa" "$work/mesa-empty" "$work/programs"
  times[cold]+="$(start "$work/mesa" --program-cache "$work/programs") "
  times[driver]+="$(start "$work/mesa") "
  rm -rf "$work/mesa-empty"
  times[binaries]+="$(start "$work/mesa-empty" --program-cache "$work/programs") "
  times[both]+="$(start "$work/mesa" --program-cache "$work/programs") "
done

median() { tr ' ' '\n' <<<"$1" | sed '/^$/d' | sort -g | awk '{v[NR] = $1} END {print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2}'; }
cold=$(median "${times[cold]}")
stats=$(MESA_SHADER_CACHE_DIR=$work/mesa "$jcf_render" --sheet "${bundles[@]}" --molecule "$molecule" \
  -o "$work/sheet.png" --size 32x24 --stats)
renderer=$(sed -n 's/^context: //p' <<<"$stats" | sed 's/"/\\"/g')
programs=$(sed -n 's/.*: \([0-9]*\) programs built.*/\1/p' <<<"$stats" | awk '{s += $1} END {print s}')
mkdir -p "$(dirname "$out")"
{
  echo "{"
  echo "  \"what\": \"time to build the programs of the four paper bundles at start-up, one process per start\","
  echo "  \"device\": \"$renderer\","
  echo "  \"programs\": $programs,"
  echo "  \"rounds\": $rounds,"
  echo "  \"conditions\": {"
  first=1
  for c in cold driver binaries both; do
    m=$(median "${times[$c]}")
    [[ $first == 1 ]] || echo ","
    first=0
    printf '    "%s": {"median_ms": %s, "ratio_to_cold": %s, "samples_ms": [%s]}' "$c" "$m" \
      "$(awk -v a="$m" -v b="$cold" 'BEGIN {printf "%.3f", a / b}')" \
      "$(sed 's/ $//; s/ /, /g' <<<"${times[$c]}")"
  done
  echo
  echo "  }"
  echo "}"
} >"$out"
cat "$out"
