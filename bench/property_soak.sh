#!/usr/bin/env bash
# The property test's check (tests/property/README.md) over many seeded random JCFs: each is
# compiled, written and read back as a bundle, rendered on Mesa llvmpipe and probed for
# NaN/Inf. Writes bench/results/property_soak.json: configs tried, passed, failed, failures per
# stage, the first failure of each kind shrunk to a minimal JCF, wall time, seconds per config,
# the jcfc version and the seed. The exit status is the soak command's: 0 when every config
# held the property, 1 when some failed (the tally is written either way).
#   COUNT (default 10000), SEED (default 1), OUT, SOAK (the jcf_property_soak binary)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
soak=${SOAK:-$root/build/bin/jcf_property_soak}
count=${COUNT:-10000}
seed=${SEED:-1}
out=${OUT:-$root/bench/results/property_soak.json}
if [[ ! -x $soak ]]; then
  echo "property_soak.sh: $soak not built; run: cmake --build build --target jcf_property_soak" >&2
  exit 2
fi
mkdir -p "$(dirname "$out")"
exec "$soak" --count "$count" --seed "$seed" --out "$out"
