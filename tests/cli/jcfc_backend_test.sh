#!/usr/bin/env bash
# jcfc compile --backend mesa-valhall with stand-in bifrost_compiler scripts, so that the path
# is tested on every machine (docs/budget.md "Mesa's figures beside the model"): figures
# beside the model's in the text, Markdown and JSON reports, the same reports at any -j, one
# tool run per distinct program, a failing, crashing or hanging tool only a warning, a missing
# tool or a profile without a GPU "model only", and the option's usage errors.
set -u
jcfc=$1 root=$(cd "$2" && pwd)
source "$(dirname "$0")/test_lib.sh"
data=$root/tests/backend/data
cache=(--cache-dir "$work/cache")
future=$root/configs/future.json

# Prints the real statistics captured from Mesa 22.3.6 for the GPU it is asked for, after
# checking it was run the way jcfc must run it; counts its runs.
mkdir -p "$work/mesa/bin" "$work/mesa/src"
fake=$work/mesa/bin/bifrost_compiler
cat >"$fake" <<SH
#!/bin/sh
echo run >>"$work/runs"
[ "\$2 \$3 \$4" = "compile program.vert program.frag" ] || { echo "bad arguments: \$*"; exit 9; }
[ -s program.vert ] && [ -s program.frag ] || { echo "no sources in \$(pwd)"; exit 9; }
[ "\$BIFROST_MESA_DEBUG" = shaderdb ] || { echo "BIFROST_MESA_DEBUG unset"; exit 9; }
case "\$1" in
  --gpu=Mali-G57) cat "$data/shaderdb-future-atom-G57.txt" >&2 ;;
  --gpu=Mali-G52) cat "$data/shaderdb-future-atom-G52.txt" >&2 ;;
  *) echo "Unknown GPU \$1" >&2; exit 1 ;;
esac
SH
chmod +x "$fake"

"$jcfc" compile "$future" -o "$work/plain.bundle" "${cache[@]}" --report "$work/plain.json" \
  --report "$work/plain.md" >"$work/plain.txt" 2>"$work/plain.err"
check "no --backend: model only, said under the table" \
  "[[ $? -eq 0 ]] && grep -q '^  Mesa figures: none, model only: no --backend given$' '$work/plain.txt' && grep -q '^Mesa figures: none, model only: no --backend given$' '$work/plain.md' && ! grep -q 'Mesa frag cyc' '$work/plain.txt'"

"$jcfc" compile "$future" -o "$work/f.bundle" "${cache[@]}" --backend "mesa-valhall=$fake" \
  --report "$work/f.json" --report "$work/f.md" >"$work/f.txt" 2>"$work/f.err"
check "with a tool: compiled, no warning" "[[ $? -eq 0 ]] && [[ ! -s '$work/f.err' ]]"
check "the table has Mesa's columns" "grep -q 'verdict  Mesa frag cyc  Mesa bound  Mesa vert cyc' '$work/f.txt'"
check "a row: Mesa's fragment cycles, bound pipe, position+varying cycles" \
  "grep -Eq '^  atom.future .* PASS +1\.64 +fma +4\.00\+7\.00 *$' '$work/f.txt'"
check "the line under the table names tool, version and GPU" \
  "grep -qF '  Mesa figures: $fake (Mesa version unknown) for Mali-G57; Mesa counts every instruction once' '$work/f.txt'"
check "markdown has the columns and the line" \
  "grep -q '| verdict | Mesa frag cyc | Mesa bound | Mesa vert cyc |' '$work/f.md' && grep -qF 'Mesa figures: $fake (Mesa' '$work/f.md'"
check "the verdicts and the bundle are the model's" "cmp -s '$work/f.bundle' '$work/plain.bundle'"
python3 - "$work/f.json" "$work/plain.json" <<'PY' && echo "ok: json report: model, mesa, sourceDigest" || fail=1
import json, re, sys
r, plain = json.load(open(sys.argv[1])), json.load(open(sys.argv[2]))
assert r["backend"]["used"] and r["backend"]["gpu"] == "Mali-G57", r["backend"]
assert r["backend"]["mesaVersion"] == "unknown"
assert plain["backend"] == {"used": False, "modelOnly": "no --backend given"}, plain["backend"]
for p, q in zip(r["programs"], plain["programs"]):
    assert re.fullmatch("[0-9a-f]{64}", p["sourceDigest"]) and p["sourceDigest"] == q["sourceDigest"]
    assert "mesa" not in q and p["verdict"] == q["verdict"] and p["model"] == q["model"]
    for stage in ("vertex", "fragment"):
        m = p["model"][stage]
        assert set(m["total"]) == {"fma", "cvt", "sfu", "texture", "loadStore", "varying", "cycles", "bound"}
        assert m["longestPath"]["cycles"] == max(v for k, v in m["longestPath"].items() if k not in ("cycles", "bound"))
    assert p["model"]["fragment"]["longestPath"]["cycles"] == p["fragmentCycles"]
    mesa = p["mesa"]
    assert list(mesa) == ["position", "varying", "fragment"], mesa
    f = mesa["fragment"]
    assert f["stage"] == "MESA_SHADER_FRAGMENT" and f["format"] == "valhall"
    assert f["instructions"] == 189 and f["cycles"] == 1.640625 and f["bound"] == "fma", f
    assert f["texture"] == 0.25 and f["varying"] == 1.0625 and f["quadwords"] == 96
    assert {"spills", "fills", "loops", "threads"} <= set(f)
assert len({p["sourceDigest"] for p in r["programs"]}) == len(r["programs"])
PY
check "one tool run per program" "[[ \$(wc -l <'$work/runs') -eq \$(grep -c '\"sourceDigest\"' '$work/f.json') ]]"

# Byte-identical at any -j; several configs in one call run a shared program once.
for j in 1 4; do
  "$jcfc" compile "$future" -o "$work/j$j.bundle" -j $j --quiet "${cache[@]}" --backend "mesa-valhall=$fake" \
    --report "$work/j$j.json" --report "$work/j$j.md" >"$work/j$j.txt" 2>&1
done
check "-j 1 and -j 4 give the same reports" \
  "cmp -s '$work/j1.json' '$work/j4.json' && cmp -s '$work/j1.md' '$work/j4.md' && cmp -s '$work/j1.txt' '$work/j4.txt'"
rm -f "$work/runs"
"$jcfc" compile "$root/configs/advertisement.json" "$future" -o "$work/both" "${cache[@]}" \
  --backend "mesa-valhall=$fake" --report x.json >/dev/null 2>&1
distinct=$(cat "$work/both/advertisement.report.json" "$work/both/future.report.json" |
  grep '"sourceDigest"' | sort -u | wc -l)
check "two configs: one tool run per distinct program ($distinct)" \
  "[[ \$(wc -l <'$work/runs') -eq $distinct ]] && [[ $distinct -lt \$(cat '$work/both/'*.json | grep -c '\"sourceDigest\"') ]]"

# Bifrost figures on the low-end profile's Mali-G52; the version from the tool's source tree.
echo 99.1.0 >"$work/mesa/src/VERSION"
echo "project('mesa')" >"$work/mesa/src/meson.build"
"$jcfc" compile "$future" -o "$work/low.bundle" --profile low-end "${cache[@]}" \
  --backend "mesa-valhall=$fake" --report "$work/low.json" >"$work/low.txt" 2>&1
check "low-end: Mali-G52, Bifrost figures, the Mesa version from VERSION" \
  "grep -qF '(Mesa 99.1.0) for Mali-G52' '$work/low.txt' && grep -Eq '^  atom.future .* PASS +5\.12 +arith +3\.00\+9\.00 *$' '$work/low.txt' && grep -q '\"format\": \"bifrost\"' '$work/low.json' && grep -q '\"preloads\": 14' '$work/low.json'"

# JCF_MESA_DIR is looked in without an explicit path.
JCF_MESA_DIR=$work/mesa "$jcfc" compile "$future" -o "$work/env.bundle" "${cache[@]}" \
  --backend mesa-valhall >"$work/env.txt" 2>&1
(cd "$work/mesa" && "$jcfc" compile "$future" -o "$work/rel.bundle" "${cache[@]}" \
  --backend mesa-valhall=./bin/bifrost_compiler >"$work/rel.txt" 2>&1)
check "a relative PATH is taken from the working directory" \
  "grep -qF 'Mesa figures: $fake (Mesa 99.1.0) for Mali-G57' '$work/rel.txt'"
check "\$JCF_MESA_DIR/bin/bifrost_compiler is found" "grep -qF 'Mesa figures: $fake (Mesa 99.1.0) for Mali-G57' '$work/env.txt'"

# A tool that fails, crashes or hangs: warnings, the bundle still written, the reason reported.
printf '#!/bin/sh\necho "error: 0:12(3): undeclared identifier"\nexit 1\n' >"$work/failing"
printf '#!/bin/sh\nkill -SEGV $$\n' >"$work/crashing"
printf '#!/bin/sh\nsleep 60\n' >"$work/hanging"
chmod +x "$work/failing" "$work/crashing" "$work/hanging"
"$jcfc" compile "$future" -o "$work/fail.bundle" "${cache[@]}" --backend "mesa-valhall=$work/failing" \
  --report "$work/fail.json" >"$work/fail.txt" 2>"$work/fail.err"
check "a failing tool: exit 0, bundle written" "[[ $? -eq 0 ]] && cmp -s '$work/fail.bundle' '$work/plain.bundle'"
check "a failing tool: a warning per program with its info log" \
  "grep -q 'future.json: warning: --backend mesa-valhall: bifrost_compiler failed on program atom.future: exit status 1: error: 0:12(3): undeclared identifier; no Mesa figures for it' '$work/fail.err'"
check "a failing tool: said in the report" \
  "grep -q '^  Mesa failed on program atom.future: exit status 1: error: 0:12(3)' '$work/fail.txt' && grep -Eq '^  atom.future .* PASS +failed +- +- *$' '$work/fail.txt' && grep -q '\"error\": \"exit status 1: error: 0:12(3): undeclared identifier\"' '$work/fail.json'"
"$jcfc" compile "$future" -o "$work/crash.bundle" "${cache[@]}" --backend "mesa-valhall=$work/crashing" \
  >"$work/crash.txt" 2>"$work/crash.err"
check "a crashing tool: a clear failure" \
  "[[ $? -eq 0 ]] && grep -q 'failed on program atom.future: crashed, killed by signal 11 (SIGSEGV: Segmentation fault)' '$work/crash.err'"
start=$SECONDS
mkdir -p "$work/tmp"
TMPDIR=$work/tmp "$jcfc" compile "$root/configs/scientific.json" -o "$work/hang.bundle" "${cache[@]}" -j 2 \
  --backend "mesa-valhall=$work/hanging" --backend-timeout 1 >"$work/hang.txt" 2>"$work/hang.err"
status=$?
check "a hanging tool is killed after --backend-timeout" \
  "[[ $status -eq 0 ]] && (( SECONDS - start < 20 )) && grep -q 'timed out after 1 s (killed)' '$work/hang.err' && grep -q 'Mesa failed on program atom.science: timed out' '$work/hang.txt'"
check "the hanging tool is not left running" "! pgrep -f '$work/hanging' >/dev/null"
check "no temporary directory is left behind" "[[ -z \$(ls -A '$work/tmp') ]]"

# A missing tool, a profile without a GPU: model only, a warning, never a failed compile.
"$jcfc" compile "$future" -o "$work/missing.bundle" "${cache[@]}" --backend "mesa-valhall=$work/none" \
  --report "$work/missing.json" >"$work/missing.txt" 2>"$work/missing.err"
check "a missing tool: exit 0 and model only, saying where it looked" \
  "[[ $? -eq 0 ]] && grep -qF 'jcfc: warning: --backend mesa-valhall: bifrost_compiler not found at $work/none' '$work/missing.err' && grep -qF 'Mesa figures: none, model only: bifrost_compiler not found at $work/none' '$work/missing.txt' && ! grep -q 'Mesa frag cyc' '$work/missing.txt' && grep -q '\"used\": false' '$work/missing.json'"
mkdir -p "$work/empty" "$work/home"
env -u JCF_MESA_DIR -u XDG_CACHE_HOME HOME="$work/home" PATH="$work/empty" \
  "$jcfc" compile "$future" -o "$work/nowhere.bundle" "${cache[@]}" --backend mesa-valhall \
  >"$work/nowhere.txt" 2>"$work/nowhere.err"
check "no tool anywhere: the places looked at are listed" \
  "[[ $? -eq 0 ]] && grep -qF 'not found at $work/home/.cache/jcf-mesa/bin/bifrost_compiler, $work/empty/bifrost_compiler' '$work/nowhere.txt'"
"$jcfc" compile "$future" -o "$work/es3.bundle" --profile es3-minimum "${cache[@]}" \
  --backend "mesa-valhall=$fake" >"$work/es3.txt" 2>"$work/es3.err"
check "a profile without a GPU: model only" \
  "[[ $? -eq 0 ]] && grep -q 'model only: profile es3-minimum names no GPU' '$work/es3.txt' && grep -q 'warning: --backend mesa-valhall: profile es3-minimum names no GPU; model only' '$work/es3.err'"

# Usage.
for bad in "--backend mesa" "--backend mesa-valhall=" "--backend" "--backend-timeout 0" "--backend-timeout x"; do
  # shellcheck disable=SC2086
  "$jcfc" compile "$future" -o "$work/u.bundle" $bad >/dev/null 2>"$work/u.err"
  check "'$bad' is a usage error" "[[ $? -eq 2 ]] && grep -q 'backend' '$work/u.err'"
done
"$jcfc" compile "$future" -o "$work/eq.bundle" "${cache[@]}" "--backend=mesa-valhall=$fake" >"$work/eq.txt" 2>&1
check "--backend=mesa-valhall=PATH" "grep -q 'Mesa frag cyc' '$work/eq.txt'"
"$jcfc" --help >"$work/help.txt"
check "--help documents --backend" "grep -q -- '--backend mesa-valhall\[=PATH\]' '$work/help.txt' && grep -q -- '--backend-timeout' '$work/help.txt'"
exit $fail
