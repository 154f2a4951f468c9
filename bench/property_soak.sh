#!/usr/bin/env bash
# The property test's check (tests/property/README.md) over many seeded random JCFs: each is
# compiled, written and read back as a bundle, rendered on Mesa llvmpipe and probed for
# NaN/Inf. Writes bench/results/property_soak.json: configs tried, passed, failed, failures per
# stage, the first failure of each kind shrunk to a minimal JCF, wall time, seconds per config,
# the jcfc version and the seed. The seeds are split into JOBS consecutive shards, one soak
# process each (one GLES context per process), and the shard tallies merged. Exits 0 when every
# config held the property, 1 when some failed (the tally is written either way).
#   COUNT (default 10000), SEED (default 1), JOBS (default nproc), OUT, SOAK (the binary)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
soak=${SOAK:-$root/build/bin/jcf_property_soak}
count=${COUNT:-10000}
seed=${SEED:-1}
jobs=${JOBS:-$(nproc)}
out=${OUT:-$root/bench/results/property_soak.json}
if [[ ! -x $soak ]]; then
  echo "property_soak.sh: $soak not built; run: cmake --build build --target jcf_property_soak" >&2
  exit 2
fi
mkdir -p "$(dirname "$out")"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
start=$(date +%s.%N)
pids=()
for ((j = 0; j < jobs; ++j)); do
  first=$((seed + count * j / jobs))
  n=$((seed + count * (j + 1) / jobs - first))
  ((n > 0)) || continue
  "$soak" --count "$n" --seed "$first" --out "$work/shard$j.json" >"$work/shard$j.log" 2>&1 &
  pids+=($!)
done
status=0
for pid in "${pids[@]}"; do wait "$pid" || status=$?; done
((status <= 1)) || { cat "$work"/shard*.log >&2; exit "$status"; }
python3 - "$out" "$start" "$seed" "$jobs" "$work"/shard*.json <<'PY'
import json, sys, time
out, start, seed, jobs, shards = sys.argv[1], float(sys.argv[2]), int(sys.argv[3]), int(sys.argv[4]), sys.argv[5:]
parts = [json.load(open(p)) for p in shards]
tally = {k: parts[0][k] for k in ("jcfc_version", "image_size", "renderer")}
tally["first_seed"] = seed
tally["jobs"] = jobs
for k in ("configs_tried", "passed", "failed"):
    tally[k] = sum(p[k] for p in parts)
tally["failures_by_stage"] = {}
for p in parts:
    for stage, n in p["failures_by_stage"].items():
        tally["failures_by_stage"][stage] = tally["failures_by_stage"].get(stage, 0) + n
tally["failed_seeds"] = sorted(s for p in parts for s in p["failed_seeds"])
tally["shrunk_first_failures"] = [f for p in parts for f in p["shrunk_first_failures"]]
for k in ("check_seconds", "shrink_seconds"):
    tally[k] = round(sum(p[k] for p in parts), 3)
tally["seconds_per_config"] = round(tally["check_seconds"] / max(1, tally["configs_tried"]), 4)
tally["wall_seconds"] = round(time.time() - start, 1)
json.dump(tally, open(out, "w"), indent=2)
open(out, "a").write("\n")
print(f"{tally['configs_tried']} configs, {tally['failed']} failed, "
      f"{tally['seconds_per_config']} s per config, {tally['wall_seconds']} s wall, {jobs} jobs -> {out}")
PY
exit "$status"
