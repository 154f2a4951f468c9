#!/usr/bin/env bash
# Build-time compilation at scale (issue 10): 1,000 seeded random valid JCFs
# (bench/scale/generate_configs.py), compiled cold by one `jcfc compile CONFIG... -o DIR` call
# for growing prefixes of the set; time against configs and against distinct variants (programs
# whose code differs, counted from the bundles). Also: 100 random configs against 10 configs
# repeated 10 times, one process per config sharing the cache against one call, -j 1 against
# -j N, and the whole set warm. Writes bench/results/scale.json and scale.md.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
jcfc=${JCFC:-$root/build/bin/jcfc}
jobs=$(nproc)
out=${OUT:-$root/bench/results}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
python3 "$root/bench/scale/generate_configs.py" --count 1000 --seed 1 --out "$work/configs"
mapfile -t all < <(ls "$work/configs"/*.json)

seconds() { local s; s=$(date +%s.%N); "$@" >/dev/null 2>&1 || true; awk -v a="$s" -v b="$(date +%s.%N)" 'BEGIN {printf "%.2f", b - a}'; }
# Distinct variants among the bundles in $1: programs with different vertex or fragment code.
distinct() {
  python3 - "$jcfc" "$1" <<'PY'
import glob, json, subprocess, sys
jcfc, folder = sys.argv[1], sys.argv[2]
seen, total = set(), 0
for bundle in sorted(glob.glob(folder + "/*.bundle")):
    doc = json.loads(subprocess.run([jcfc, "inspect", "--json", bundle], capture_output=True,
                                    check=True).stdout)
    for p in doc["programs"]:
        total += 1
        seen.add((p["vertexSource"], p["fragmentSource"]))
print(len(seen), total)
PY
}
cold() {  # cold CONFIG... : one call on an empty cache, -j $jobs; prints seconds
  rm -rf "$work/cache" "$work/out"
  seconds "$jcfc" compile "$@" -o "$work/out" --cache-dir "$work/cache" -j "$jobs" --quiet
}

rows=""
for n in 10 30 100 300 1000; do
  t=$(cold "${all[@]:0:n}")
  read -r d p < <(distinct "$work/out")
  rows+="    {\"configs\": $n, \"programs\": $p, \"distinct_variants\": $d, \"cold_s\": $t},"$'\n'
  echo "configs $n: $t s, $d distinct of $p programs"
  cold1000=$t
done
warm=$(seconds "$jcfc" compile "${all[@]}" -o "$work/out" --cache-dir "$work/cache" -j "$jobs" --quiet)
echo "warm 1000: $warm s"

# 100 random configs against the first 10 repeated 10 times (under other names).
mkdir -p "$work/repeated"
for r in $(seq 0 9); do for i in $(seq 0 9); do cp "${all[$i]}" "$work/repeated/r${r}_$i.json"; done; done
t100=$(cold "${all[@]:0:100}")
read -r d100 _ < <(distinct "$work/out")
t10x10=$(cold "$work"/repeated/*.json)
read -r d10x10 _ < <(distinct "$work/out")

# A build system's way: one process per config, all sharing one cache, one after another.
one_process_each() {
  mkdir -p "$work/out"
  for c in "$@"; do
    "$jcfc" compile "$c" -o "$work/out/$(basename "$c" .json).bundle" --cache-dir "$work/cache" \
      -j "$jobs" --quiet >/dev/null 2>&1 || true
  done
}
rm -rf "$work/cache" "$work/out"
perprocess=$(seconds one_process_each "${all[@]:0:100}")
rm -rf "$work/cache" "$work/out"
j1=$(seconds "$jcfc" compile "${all[@]:0:100}" -o "$work/out" --cache-dir "$work/cache" -j 1 --quiet)
jN=$t100

ratio() { awk -v a="$1" -v b="$2" 'BEGIN {printf "%.2f", (b > 0) ? a / b : 0}'; }
{
  echo "{"
  echo "  \"machine\": \"$jobs cores\", \"jobs\": $jobs,"
  echo "  \"curve\": ["
  printf '%s' "${rows%,$'\n'}"
  echo
  echo "  ],"
  echo "  \"warm_1000_s\": $warm, \"warm_over_cold_1000\": $(ratio "$warm" "$cold1000"),"
  echo "  \"random_100\": {\"cold_s\": $t100, \"distinct_variants\": $d100},"
  echo "  \"repeated_10x10\": {\"cold_s\": $t10x10, \"distinct_variants\": $d10x10},"
  echo "  \"time_ratio_100_over_10x10\": $(ratio "$t100" "$t10x10"), \"variant_ratio_100_over_10x10\": $(ratio "$d100" "$d10x10"),"
  echo "  \"one_process_per_config_100_s\": $perprocess, \"one_call_100_s\": $t100,"
  echo "  \"j1_100_s\": $j1, \"jN_100_s\": $jN, \"speedup_jN\": $(ratio "$j1" "$jN")"
  echo "}"
} >"$out/scale.json"
cat "$out/scale.json"
