#!/usr/bin/env bash
# Whole-config compile time, as a build system pays it: one jcfc process per compile, for the
# four paper configs and the costliest config the limits allow (bench/configs/max_everything.json:
# over budget, so every suggested fix is measured). Cold (--no-cache) at -j 1 and -j N (N = the
# cores), and warm (nothing changed: every program in the variant cache) at -j N, interleaved in
# every round so that machine noise hits them alike. Writes bench/results/compile.json: medians
# of wall and user CPU seconds, the -j 1 / -j N wall ratio, warm / cold, and over-budget /
# in-budget for one JCF.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
jcfc=${JCFC:-$root/build/bin/jcfc}
rounds=${ROUNDS:-3}
jobs=$(nproc)
out=${OUT:-$root/bench/results/compile.json}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# over_budget is tests/cli/over_budget.json on the mid-range profile (over: every fix is tried);
# in_budget the same JCF on es3-minimum, where it passes: their ratio is what the fixes cost.
configs=(advertisement education scientific future max_everything over_budget in_budget)
path() {
  case $1 in
    max_everything) echo "$root/bench/configs/$1.json" ;;
    over_budget | in_budget) echo "$root/tests/cli/over_budget.json" ;;
    *) echo "$root/configs/$1.json" ;;
  esac
}
profile() { [[ $1 == in_budget ]] && echo es3-minimum || echo mid-range; }

for c in "${configs[@]}"; do  # fill the cache for the warm runs
  "$jcfc" compile "$(path "$c")" -o "$work/$c.bundle" --profile "$(profile "$c")" \
    --cache-dir "$work/cache" --quiet >/dev/null 2>&1 || true
done
declare -A wall user
for ((r = 0; r < rounds; r++)); do
  for c in "${configs[@]}"; do
    for run in 1 "$jobs" warm; do
      if [[ $run == warm ]]; then cache=(--cache-dir "$work/cache" -j "$jobs"); else cache=(--no-cache -j "$run"); fi
      /usr/bin/time -f "%e %U" -o "$work/t" "$jcfc" compile "$(path "$c")" -o "$work/$c.bundle" \
        --profile "$(profile "$c")" "${cache[@]}" --quiet >/dev/null 2>&1 || true
      read -r w u < <(tail -n 1 "$work/t")  # after "Command exited with non-zero status"
      wall[$c.$run]+="$w "
      user[$c.$run]+="$u "
    done
  done
done

median() { tr ' ' '\n' <<<"$1" | sed '/^$/d' | sort -g | awk '{v[NR] = $1} END {print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2}'; }
{
  echo "{"
  echo "  \"machine\": \"$(nproc) cores, $(uname -m)\", \"rounds\": $rounds, \"jobs\": $jobs,"
  echo "  \"configs\": {"
  n=0
  for c in "${configs[@]}"; do
    w1=$(median "${wall[$c.1]}") wn=$(median "${wall[$c.$jobs]}") ww=$(median "${wall[$c.warm]}")
    u1=$(median "${user[$c.1]}") un=$(median "${user[$c.$jobs]}")
    ratio=$(awk -v a="$w1" -v b="$wn" 'BEGIN {printf "%.2f", (b > 0) ? a / b : 0}')
    warm=$(awk -v a="$ww" -v b="$wn" 'BEGIN {printf "%.3f", (b > 0) ? a / b : 0}')
    n=$((n + 1))
    sep=$([[ $n -lt ${#configs[@]} ]] && echo "," || true)
    echo "    \"$c\": {\"wall_j1_s\": $w1, \"wall_jN_s\": $wn, \"user_j1_s\": $u1, \"user_jN_s\": $un, \"speedup_jN\": $ratio, \"wall_warm_s\": $ww, \"warm_over_cold\": $warm}$sep"
  done
  echo "  },"
  over=$(median "${wall[over_budget.1]}") in=$(median "${wall[in_budget.1]}")
  echo "  \"over_budget_over_in_budget_j1\": $(awk -v a="$over" -v b="$in" 'BEGIN {printf "%.2f", (b > 0) ? a / b : 0}')"
  echo "}"
} >"$out"
cat "$out"
