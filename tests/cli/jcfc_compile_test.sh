#!/usr/bin/env bash
# jcfc compile / inspect as a build system and a person use them.
set -u
jcfc=$1 root=$2
source "$(dirname "$0")/test_lib.sh"

"$jcfc" compile "$root/configs/advertisement.json" -o "$work/ad.bundle" >"$work/out.txt" 2>&1
check "compile exits 0" "[[ $? -eq 0 ]]"
check "compile prints passes" "grep -q 'pass ssao.occlusion' '$work/out.txt'"
check "compile prints what it skipped" "grep -q 'skipped:.*near layer' '$work/out.txt'"
check "no temporary left behind" "[[ ! -e '$work/ad.bundle.tmp' ]]"

"$jcfc" compile "$root/tests/jcf/bad/out_of_range.json" -o "$work/bad.bundle" >"$work/err.txt" 2>&1
check "invalid config exits 1" "[[ $? -eq 1 ]]"
check "invalid config writes no bundle" "[[ ! -e '$work/bad.bundle' ]]"
check "invalid config shows diagnostics" "grep -q 'out_of_range.json:6:32: error' '$work/err.txt'"

# A setting that makes an effect invisible (issue 13): a warning in check (text and --json) and
# in compile's output; the config stays valid and compiles; --warnings-as-errors fails it.
cat >"$work/dark.json" <<'JCF'
{"mapping": {"atom": "s"},
 "shaders": [{"name": "s", "shader": "toon", "properties": {"steps": 3}}],
 "lights": [{"type": "directional", "position": [1, 1, 1], "intensity": 0}]}
JCF
dark_warning='dark.json:3:73: warning: /lights/0/intensity: intensity 0: this light lights nothing'
"$jcfc" check "$work/dark.json" >"$work/dark.txt" 2>&1
check "an invisible effect is only a warning" "[[ $? -eq 0 ]]"
check "check names it with line:column and pointer" "grep -qF '$dark_warning' '$work/dark.txt'"
check "check gives its fix" "grep -qF 'dark.json:3:73: note: use intensity 1' '$work/dark.txt'"
"$jcfc" check --warnings-as-errors "$work/dark.json" >/dev/null 2>&1
check "--warnings-as-errors fails on it" "[[ $? -eq 1 ]]"
"$jcfc" check --json "$work/dark.json" >"$work/dark.json.out"
python3 - "$work/dark.json.out" <<'PY' && echo "ok: check --json has it" || fail=1
import json, sys
f = json.load(open(sys.argv[1]))["files"][0]
assert f["valid"], f
[d] = f["diagnostics"]
assert (d["severity"], d["line"], d["column"], d["pointer"]) == ("warning", 3, 73, "/lights/0/intensity"), d
assert d["message"].startswith("intensity 0: this light lights nothing") and d["fix"], d
PY
"$jcfc" compile "$work/dark.json" -o "$work/dark.bundle" >"$work/dark.out" 2>&1
check "it compiles" "[[ $? -eq 0 && -s '$work/dark.bundle' ]]"
check "compile prints it" "grep -qF '$dark_warning' '$work/dark.out'"
"$jcfc" compile --warnings-as-errors "$work/dark.json" -o "$work/dark-strict.bundle" \
  >"$work/dark-strict.out" 2>&1
check "compile --warnings-as-errors fails on it" "[[ $? -eq 1 && ! -e '$work/dark-strict.bundle' ]]"
check "and says why" "grep -qF '1 warning(s) with --warnings-as-errors' '$work/dark-strict.out'"
"$jcfc" compile --warnings-as-errors "$root/configs/future.json" -o "$work/future-strict.bundle" \
  >/dev/null 2>&1
check "a config without warnings still compiles with it" "[[ $? -eq 0 && -s '$work/future-strict.bundle' ]]"

"$jcfc" compile "$root/configs/future.json" >/dev/null 2>&1
check "compile without -o is a usage error" "[[ $? -eq 2 ]]"

"$jcfc" inspect --json "$work/ad.bundle" >"$work/ad.json"
check "inspect --json exits 0" "[[ $? -eq 0 ]]"
python3 - "$work/ad.json" <<'PY' && echo "ok: inspect --json has the documented fields" || fail=1
import json, sys
d = json.load(open(sys.argv[1]))
for key in ("passes", "programs", "targets", "camera", "lights", "compilerVersion", "sourceName",
            "sourceHash"):
    assert key in d, key
p = d["passes"][0]
assert {"name", "program", "programName", "colorTargets", "depthTarget", "inputs"} <= set(p), p
prog = d["programs"][0]
assert prog["vertexSource"].startswith("#version 300 es") and prog["fragmentSource"].startswith("#version 300 es")
names = [p["name"] for p in d["programs"]]
assert all(names[p["program"]] == p["programName"] for p in d["passes"] if p["kind"] != "resolve")
# MSAA (the profile's 4x): one resolve pass, no program, naming what it averages into what.
[r] = [p for p in d["passes"] if p["kind"] == "resolve"]
assert "programName" not in r and r["resolves"], r
# Only the colour: the post effects' depth and normals come from the single-sampled prepass.
assert {x["destinationName"] for x in r["resolves"]} == {"scene.color"}, r
groups = d["renderPasses"]
assert sum(g["passCount"] for g in groups) == len(d["passes"]), groups
assert any(g["passCount"] > 1 for g in groups), groups
assert sum(t["role"] == "output" for t in d["targets"]) == 1
for prog in d["programs"]:
    for u in prog["uniforms"]:
        assert u["meaning"], u
PY
"$jcfc" inspect --source atom.advert "$work/ad.bundle" >"$work/src.txt"
check "inspect --source prints both stages" "[[ \$(grep -c '#version 300 es' '$work/src.txt') -eq 2 ]]"
"$jcfc" inspect --source nosuch "$work/ad.bundle" >/dev/null 2>&1
check "inspect --source unknown program exits 1" "[[ $? -eq 1 ]]"

# The hull's reach: Education's toon hull_size 0.45, on connectors 0.45 * sqrt(2); none without hulls.
"$jcfc" compile "$root/configs/education.json" -o "$work/ed.bundle" >/dev/null 2>&1
"$jcfc" inspect "$work/ed.bundle" >"$work/ed.txt"
check "inspect shows the hull reach" \
  "grep -q '^camera: perspective, framed with hulls reaching 0.636396 x object radius outside$' '$work/ed.txt'"
"$jcfc" inspect --json "$work/ed.bundle" | grep -q '"hullReach": 0.636396'
check "inspect --json has camera.hullReach" "[[ $? -eq 0 ]]"
"$jcfc" inspect "$work/ad.bundle" >"$work/ad.txt"
check "a bundle without hulls shows no reach" "grep -q '^camera: perspective$' '$work/ad.txt'"

head -c 200 "$work/ad.bundle" >"$work/truncated.bundle"
"$jcfc" inspect "$work/truncated.bundle" >/dev/null 2>"$work/trunc.txt"
check "truncated bundle exits 1" "[[ $? -eq 1 ]]"
check "truncated bundle says why" "grep -qi 'truncated\|past the end\|needs' '$work/trunc.txt'"

# Outputs never clobber an input, a device or each other: usage errors before any work.
cp "$root/configs/future.json" "$work/f.json"
cp "$work/f.json" "$work/f.orig"
"$jcfc" compile "$work/f.json" -o "$work/f.json" >/dev/null 2>"$work/same.err"
check "-o equal to the config is refused, the config kept" \
  "[[ $? -eq 2 ]] && grep -q 'is the input' '$work/same.err' && cmp -s '$work/f.json' '$work/f.orig'"
"$jcfc" compile "$work/f.json" -o "$work/f.bundle" --report "$work/f.json" >/dev/null 2>&1
check "--report equal to the config is refused" "[[ $? -eq 2 ]] && cmp -s '$work/f.json' '$work/f.orig'"
"$jcfc" compile "$work/f.json" -o "$work/r.md" --report "$work/r.md" >/dev/null 2>"$work/twice.err"
check "--report equal to -o is refused" "[[ $? -eq 2 ]] && grep -q 'named twice' '$work/twice.err' && [[ ! -e '$work/r.md' ]]"
"$jcfc" compile "$work/f.json" -o "$work" >/dev/null 2>"$work/dir.err"
check "-o a directory is refused" "[[ $? -eq 2 ]] && grep -q 'is a directory' '$work/dir.err'"
"$jcfc" compile "$work/f.json" -o /dev/null >/dev/null 2>"$work/dev.err"
check "-o a device is refused, the device kept" \
  "[[ $? -eq 2 ]] && grep -q 'not a regular file' '$work/dev.err' && [[ -c /dev/null ]]"
"$jcfc" compile "$work/f.json" -o "$work/vcache" --cache-dir "$work/vcache" >/dev/null 2>"$work/vc.err"
check "-o the cache directory is refused before the cache is filled" \
  "[[ $? -eq 2 ]] && grep -q 'variant cache' '$work/vc.err' && [[ ! -e '$work/vcache' ]]"
"$jcfc" compile "$work/f.json" -o "$work/vcache/f.bundle" --cache-dir "$work/vcache" >/dev/null 2>&1
check "-o inside the cache directory is refused" "[[ $? -eq 2 && ! -e '$work/vcache/f.bundle' ]]"
"$jcfc" compile "$work/f.json" -o "$work/e.bundle" --cache-dir "" >/dev/null 2>"$work/ecache.err"
check "--cache-dir '' is a usage error, not the default" \
  "[[ $? -eq 2 ]] && grep -q -- \"--cache-dir needs a directory name\" '$work/ecache.err' && [[ ! -e '$work/e.bundle' ]]"
"$jcfc" compile "$work/f.json" -o "$work/p.bundle" --quiet >/dev/null 2>&1 && chmod 600 "$work/p.bundle"
"$jcfc" compile "$work/f.json" -o "$work/p.bundle" --quiet >/dev/null 2>&1
check "a 0600 output stays 0600 when replaced" "[[ \$(stat -c %a '$work/p.bundle') == 600 ]]"
printf 'JCFBNDL\0garbage' >"$work/bad.bundle"
"$jcfc" inspect "$work/bad.bundle" >/dev/null 2>"$work/twice.txt"
check "inspect names the bundle once" "[[ \$(grep -o 'bad.bundle' '$work/twice.txt' | wc -l) == 1 ]]"
ln -s "$work/f.orig" "$work/g.bundle.tmp"
"$jcfc" compile "$work/f.json" -o "$work/g.bundle" >/dev/null 2>&1
check "a symlink at the old temporary name is not followed" \
  "[[ $? -eq 0 ]] && cmp -s '$work/f.json' '$work/f.orig' && ls '$work'/.g.bundle.* 2>/dev/null | wc -l | grep -qx 0"
for i in 1 2 3 4 5 6; do "$jcfc" compile "$root/configs/education.json" -o "$work/race.bundle" --quiet >/dev/null 2>&1 & done
for i in 1 2 3 4 5 6; do "$jcfc" compile "$root/configs/future.json" -o "$work/race.bundle" --quiet >/dev/null 2>&1 & done
wait
"$jcfc" inspect "$work/race.bundle" >/dev/null 2>&1
check "12 concurrent compiles to one -o leave one whole bundle" "[[ $? -eq 0 ]]"

# Inputs are regular files read up to a stated limit: no hang, no endless read.
mkfifo "$work/fifo.json"
timeout 10 "$jcfc" check /dev/zero >"$work/zero.txt" 2>&1
check "check /dev/zero is refused at once" "[[ $? -eq 1 ]] && grep -q 'not a regular file' '$work/zero.txt'"
timeout 10 "$jcfc" check "$work/fifo.json" >"$work/fifo.txt" 2>&1
check "check of a FIFO does not wait for a writer" "[[ $? -eq 1 ]] && grep -q 'not a regular file' '$work/fifo.txt'"
timeout 10 "$jcfc" compile "$work" -o "$work/d.bundle" >/dev/null 2>"$work/dir.txt"
check "compile of a directory says so" "[[ $? -eq 1 ]] && grep -q 'is a directory' '$work/dir.txt'"
timeout 10 "$jcfc" compile "$root/configs/future.json" -o "$work/p.bundle" --profile /dev/zero >/dev/null 2>"$work/prof.txt"
check "--profile /dev/zero is a usage error" "[[ $? -eq 2 ]] && grep -q 'not a regular file' '$work/prof.txt'"
timeout 10 "$jcfc" inspect /dev/zero >/dev/null 2>"$work/izero.txt"
check "inspect /dev/zero is refused" "[[ $? -eq 1 ]] && grep -q 'not a regular file' '$work/izero.txt'"
timeout 10 "$jcfc" inspect "$work" >/dev/null 2>"$work/idir.txt"
check "inspect of a directory says so" "[[ $? -eq 1 ]] && grep -q 'is a directory' '$work/idir.txt'"
head -c 5000000 /dev/zero | tr '\0' ' ' >"$work/huge.json"
timeout 10 "$jcfc" check "$work/huge.json" >"$work/huge.txt" 2>&1
check "a JCF over 4 MiB is refused with the limit" "[[ $? -eq 1 ]] && grep -q 'more than the 4194304 allowed' '$work/huge.txt'"
cp "$root/configs/future.json" "$work/caf$(printf '\xe9').json"
"$jcfc" compile "$work/caf$(printf '\xe9').json" -o "$work/latin1.bundle" --quiet >/dev/null 2>&1
"$jcfc" inspect --json "$work/latin1.bundle" >"$work/latin1.json" 2>&1
check "inspect --json of a bundle from a Latin-1 file name exits 0 with valid JSON" \
  "[[ $? -eq 0 ]] && python3 -c 'import json,sys; json.load(open(sys.argv[1]))' '$work/latin1.json'"
# -j: the same bytes at any thread count, in budget and over budget (reports then too).
for j in 1 4; do
  "$jcfc" compile "$root/configs/advertisement.json" -o "$work/ad.j$j.bundle" -j $j \
    --report "$work/ad.j$j.json" >/dev/null 2>&1
  "$jcfc" compile "$root/tests/cli/over_budget.json" -o "$work/over.j$j.bundle" -j$j \
    --report "$work/over.j$j.md" >/dev/null 2>&1
done
check "-j 1 and -j 4 write the same bundle and report" \
  "cmp -s '$work/ad.j1.bundle' '$work/ad.j4.bundle' && cmp -s '$work/ad.j1.json' '$work/ad.j4.json'"
check "-j 1 and -j4 give the same over-budget report" "cmp -s '$work/over.j1.md' '$work/over.j4.md'"
for bad in 0 -1 x 257 1.5; do
  "$jcfc" compile "$root/configs/advertisement.json" -o "$work/j.bundle" -j "$bad" >/dev/null 2>"$work/j.txt"
  check "-j $bad is a usage error" "[[ $? -eq 2 ]] && grep -q 'number of threads from 1 to 256' '$work/j.txt'"
done
exit $fail
