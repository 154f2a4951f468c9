#!/usr/bin/env bash
# The budget gate as a build system sees it: paper configs pass mid-range; a heavy config fails
# low-end with a message naming the variant, the limit, the amount over and the JCF fix.
set -u
jcfc=$1 root=$2
source "$(dirname "$0")/test_lib.sh"

for c in advertisement education scientific future; do
  "$jcfc" compile "$root/configs/$c.json" -o "$work/$c.bundle" --profile mid-range >"$work/$c.txt" 2>&1
  check "$c fits mid-range" "[[ $? -eq 0 ]] && grep -q '^  PASS$' '$work/$c.txt'"
done
check "the table shows the unspecialized baseline" "grep -q 'unspecialized' '$work/advertisement.txt'"

"$jcfc" compile "$root/tests/cli/over_budget.json" -o "$work/heavy.bundle" --profile low-end \
  --report "$work/heavy.json" --report "$work/heavy.md" >"$work/heavy.txt" 2>"$work/heavy.err"
check "over budget exits 1" "[[ $? -eq 1 ]]"
check "the message names variant, limit, profile, fix and saving" \
  "grep -Eq 'error: ao.occlusion: fragment cycles [0-9.]+ over the 16 of profile low-end: \"ao\" samples 64 -> 32 saves about [0-9.]+ \(/shaders/1/properties/samples\)' '$work/heavy.err'"
check "the frame total is over too" "grep -q 'error: frame fragment cycles per pixel' '$work/heavy.err'"
check "the table says OVER" "grep -q 'OVER BUDGET' '$work/heavy.txt'"
check "markdown report written" "grep -q '^# Budget: over_budget.json' '$work/heavy.md'"
check "over budget writes no bundle" "[[ ! -e '$work/heavy.bundle' ]] && grep -q 'heavy.bundle not written' '$work/heavy.err'"
python3 - "$work/heavy.json" <<'PY' && echo "ok: json report" || fail=1
import json, sys
r = json.load(open(sys.argv[1]))
assert r["verdict"] == "OVER" and r["profile"] == "low-end"
names = [p["program"] for p in r["programs"]]
assert "ao.occlusion" in names
ao = r["programs"][names.index("ao.occlusion")]
# 64 kernel samples + the centre depth, normal and noise lookups
assert ao["verdict"] == "OVER" and ao["textureSamples"] == 67, ao
assert r["frame"]["cyclesPerPixel"] > 40
assert any("samples 64 -> 32" in m for m in r["over"])
PY
"$jcfc" compile "$root/configs/future.json" -o "$work/f.bundle" --profile no-such-profile >/dev/null 2>"$work/p.err"
check "unknown profile is a usage error" "[[ $? -eq 2 ]] && grep -q 'no-such-profile' '$work/p.err'"
"$jcfc" compile "$root/configs/future.json" -o "$work/f.bundle" --report "$work/r.txt" >/dev/null 2>"$work/r.err"
check "report must be .json or .md: a usage error before any output" \
  "[[ $? -eq 2 ]] && grep -q '.json or .md' '$work/r.err' && [[ ! -e '$work/f.bundle' ]]"
exit $fail
