#!/usr/bin/env bash
# The cross-check bench itself (bench/mesa_crosscheck): the paper configs through the real
# bifrost_compiler and ir3_compiler, figures written for every GPU and the table readable by
# the calibration test. Skipped (exit 77) where scripts/build-mesa-compilers has not run.
set -u
bench=$1
source "$(dirname "$0")/test_lib.sh"
bin=${JCF_MESA_DIR:-$HOME/.cache/jcf-mesa}/bin
if [[ ! -x $bin/bifrost_compiler || ! -x $bin/ir3_compiler ]]; then
  echo "skipped: no $bin/bifrost_compiler and ir3_compiler (scripts/build-mesa-compilers builds them)"
  exit 77
fi
"$bench" --tool "$bin/bifrost_compiler" --ir3 "$bin/ir3_compiler" --paper-only \
  --results "$work" --write-table "$work/table.json" >"$work/out.txt" 2>&1
status=$?
check "the bench succeeds" "[[ $status == 0 ]]"
python3 - "$work" <<'PY' && echo "ok: figures for every GPU, table of every program" || fail=1
import json, sys
work = sys.argv[1]
r = json.load(open(f"{work}/mesa_crosscheck.json"))
gpus = {s["gpu"] for s in r["sets"]}
assert gpus == {"Mali-G57", "Mali-G78", "Mali-G52"}, gpus
for s in r["sets"]:
    assert s["failed"] == 0, s
    assert s["fragment"]["programs"] >= 15, s  # 18 distinct programs in the paper configs
    assert 0.8 <= s["fragment"]["spearman"] <= 1.0, s
assert r["adreno"] and r["adreno"][0]["programs"] >= 14, r["adreno"]
t = json.load(open(f"{work}/table.json"))
assert len(t["programs"]) == r["sets"][0]["fragment"]["programs"]
assert all("G52" in p and p["fragment"]["cycles"] > 0 for p in t["programs"])
PY
for f in mesa_crosscheck.md mesa_crosscheck_points.tsv; do
  check "$f written" "[[ -s '$work/$f' ]]"
done
exit $fail
