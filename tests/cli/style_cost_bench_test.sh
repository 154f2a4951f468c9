#!/usr/bin/env bash
# The style-cost bench itself (bench/style_cost) on a tiny frame: it runs, and the files it
# writes are well-formed and hold every style with its passes. No timing is asserted.
set -u
bench=$1
source "$(dirname "$0")/test_lib.sh"
"$bench" --size 48x32 --rounds 2 --out "$work" >"$work/out.txt" 2>&1
status=$?
check "the bench succeeds" "[[ $status == 0 ]]" || cat "$work/out.txt"
cp "$work/style_cost.json" "$work/earlier.json" 2>/dev/null
"$bench" --size 48x32 --rounds 1 --out "$work" --before "$work/earlier.json" \
  --before-label "the first run" >"$work/out2.txt" 2>&1
status=$?
check "the bench succeeds with --before" "[[ $status == 0 ]]" || cat "$work/out2.txt"
python3 - "$work" <<'PY' && echo "ok: every style with its passes and budget figures" || fail=1
import json, math, sys
work = sys.argv[1]
r = json.load(open(f"{work}/style_cost.json"))
assert (r["width"], r["height"], r["rounds"]) == (48, 32, 1), r
names = [s["name"] for s in r["styles"]]
assert names == ["advertisement", "advertisement-ssao-half", "advertisement-msaa4",
                 "scientific-msaa4", "education", "future", "scientific"], names
# The 4x rows carry the resolve pass and its budget price.
for name in ("advertisement-msaa4", "scientific-msaa4"):
    s = next(s for s in r["styles"] if s["name"] == name)
    assert any(p["pass"] == "msaa.resolve" and p["cyclesPerPixel"] > 0 for p in s["passes"]), s
for s in r["styles"]:
    assert s["passes"], s
    assert s["medianMs"] > 0 and s["cyclesPerPixel"] > 0, s
    assert all(math.isfinite(p["medianMs"]) for p in s["passes"]), s
sci = next(s for s in r["styles"] if s["name"] == "scientific")
assert sci["ratioToBaseline"] == 1, sci
PY
md=$work/style_cost.md
check "the summary names every style" \
  "grep -q '| advertisement |' '$md' && grep -q '| scientific |' '$md'"
check "the summary has the before/after table" "grep -q '## Before and after' '$md'"
exit $fail
