#!/usr/bin/env bash
# The four paper configs through Mesa's real bifrost_compiler (scripts/build-mesa-compilers):
# every program gets Mesa's figures, Valhall on mid-range (Mali-G57) and Bifrost on low-end
# (Mali-G52). Skipped (exit 77) where the tool has not been built.
set -u
jcfc=$1 root=$(cd "$2" && pwd)
source "$(dirname "$0")/test_lib.sh"
tool=${JCF_MESA_DIR:-$HOME/.cache/jcf-mesa}/bin/bifrost_compiler
if [[ ! -x $tool ]]; then
  echo "skipped: no $tool (scripts/build-mesa-compilers builds it)"
  exit 77
fi
configs=()
for c in advertisement education scientific future; do configs+=("$root/configs/$c.json"); done
for profile in mid-range:Mali-G57:valhall low-end:Mali-G52:bifrost; do
  IFS=: read -r name gpu format <<<"$profile"
  "$jcfc" compile "${configs[@]}" -o "$work/$name" --profile "$name" --cache-dir "$work/cache" \
    --backend "mesa-valhall=$tool" --report x.json >"$work/$name.txt" 2>"$work/$name.err"
  status=$?
  # Over budget on low-end is the model's verdict, not the tool's: only warnings matter here.
  check "$name: bifrost_compiler gave no warning" "! grep -q 'warning: --backend' '$work/$name.err'"
  python3 - "$gpu" "$format" "$work/$name"/*.report.json <<'PY' && echo "ok: $name: Mesa figures for every program" || fail=1
import json, sys
gpu, fmt, files = sys.argv[1], sys.argv[2], sys.argv[3:]
assert len(files) == 4, files
for f in files:
    r = json.load(open(f))
    assert r["backend"]["used"] and r["backend"]["gpu"] == gpu, r["backend"]
    for p in r["programs"]:
        m = p.get("mesa")
        assert m and "error" not in m, (f, p["program"], m)
        assert set(m) in ({"position", "varying", "fragment"}, {"vertex", "fragment"}), (p["program"], m)
        for stage in m.values():
            assert stage["format"] == fmt and stage["instructions"] > 0, stage
            assert stage["spills"] == 0 and stage["fills"] == 0, (p["program"], stage)
        assert m["fragment"]["cycles"] > 0, (p["program"], m["fragment"])
        print(f"  {r['config']:20} {p['program']:24} model {p['fragmentCycles']:6.2f}  "
              f"Mesa {m['fragment']['cycles']:6.2f} {m['fragment']['bound']}")
PY
  [[ $name == mid-range ]] && check "mid-range: the paper configs pass" "[[ $status -eq 0 ]]"
  check "$name: the version is read from the source tree" "grep -Eq 'Mesa [0-9]+\.[0-9]+' '$work/$name.txt'"
done
exit $fail
