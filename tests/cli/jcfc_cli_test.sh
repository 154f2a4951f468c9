#!/usr/bin/env bash
# The jcfc command line as a build system sees it: exit codes and parseable output.
set -u
jcfc=$1
root=$2
fail=0
expect() {  # expect STATUS DESCRIPTION -- COMMAND...
  local want=$1 what=$2
  shift 3
  "$@" >/tmp/jcfc_cli_out.$$ 2>&1
  local got=$?
  if [[ $got -ne $want ]]; then
    echo "FAIL: $what: exit $got, expected $want"; cat /tmp/jcfc_cli_out.$$; fail=1
  else
    echo "ok: $what"
  fi
}
expect 0 "paper configs are valid" -- "$jcfc" check "$root"/configs/*.json
expect 1 "a bad input is invalid" -- "$jcfc" check "$root/tests/jcf/bad/out_of_range.json"
expect 1 "valid plus invalid is invalid" -- "$jcfc" check "$root/configs/scientific.json" "$root/tests/jcf/bad/syntax_empty.json"
expect 1 "warnings can be errors" -- "$jcfc" check --warnings-as-errors "$root/configs/education.json"
expect 1 "missing file" -- "$jcfc" check /nonexistent.json
expect 2 "no arguments" -- "$jcfc"
expect 2 "no file" -- "$jcfc" check
expect 2 "unknown option" -- "$jcfc" check --frobnicate "$root/configs/future.json"
expect 2 "unknown command" -- "$jcfc" frobnicate
expect 0 "help" -- "$jcfc" --help
expect 0 "version" -- "$jcfc" --version
for command in check compile inspect serve; do
  expect 0 "$command --help" -- "$jcfc" "$command" --help
  "$jcfc" "$command" --help | grep -q "^  jcfc $command " || { echo "FAIL: $command --help lacks its usage line"; fail=1; }
  "$jcfc" help "$command" | cmp -s - <("$jcfc" "$command" --help) || { echo "FAIL: help $command differs"; fail=1; }
done
"$jcfc" compile --help | grep -q -- "--quiet" || { echo "FAIL: compile's usage lacks --quiet"; fail=1; }
expect 2 "help of an unknown command" -- "$jcfc" help frobnicate
expect 0 "check - reads standard input" -- bash -c "'$jcfc' check - <'$root/configs/scientific.json'"
expect 1 "check - with errors" -- bash -c "'$jcfc' check - <'$root/tests/jcf/bad/out_of_range.json'"
"$jcfc" check - <"$root/tests/jcf/bad/out_of_range.json" 2>/tmp/jcfc_cli_err.$$ | grep -q "^<stdin>: invalid" &&
  grep -q "^<stdin>:2:35: error: /camera/bgcolor/2" /tmp/jcfc_cli_err.$$ &&
  ! "$jcfc" check "$root/tests/jcf/bad/out_of_range.json" 2>/dev/null | grep -q "error:" &&
  echo "ok: diagnostics on standard error, the verdict on standard output" ||
  { echo "FAIL: check's streams"; fail=1; }
expect 0 "-- ends the options" -- "$jcfc" check -- "$root/configs/future.json"
expect 2 "-j=0 is refused for serve as for compile" -- "$jcfc" serve --jobs=0 "$root/configs/future.json"
expect 2 "-j0 (attached) is refused" -- "$jcfc" compile -j0 "$root/configs/future.json" -o /tmp/jcfc_cli_never.bundle
out_bundle=/tmp/jcfc_cli_out.$$.bundle
expect 0 "compile CONFIG --output=OUT.bundle -j2" -- "$jcfc" compile "$root/configs/scientific.json" \
  --output="$out_bundle" -j2 --no-cache --quiet
[[ -s $out_bundle ]] && echo "ok: --output=OUT wrote the bundle" || { echo "FAIL: no bundle at --output="; fail=1; }
rm -f "$out_bundle"
dep_dir=$(mktemp -d)
cp "$root/configs/scientific.json" "$dep_dir/a style.json"
expect 0 "compile --depfile" -- "$jcfc" compile "$dep_dir/a style.json" -o "$dep_dir/out.bundle" \
  --depfile "$dep_dir/out.d" --profile low-end --no-cache --quiet
python3 - "$dep_dir" "$root" <<'PY' && echo "ok: the depfile names the bundle, the JCF and the profile" || fail=1
import sys
d, root = sys.argv[1], sys.argv[2]
text = open(d + "/out.d").read()
expected = (d + "/out.bundle: \\\n  " + d + "/a\\ style.json \\\n  " + root +
            "/configs/budgets/low-end.json\n")
assert text == expected, (text, expected)
PY
expect 2 "--depfile with several configs" -- "$jcfc" compile "$root/configs/scientific.json" \
  "$root/configs/future.json" -o "$dep_dir/many" --depfile "$dep_dir/many.d"
expect 2 "--depfile over the JCF" -- "$jcfc" compile "$dep_dir/a style.json" -o "$dep_dir/o.bundle" \
  --depfile "$dep_dir/a style.json"
rm -rf "$dep_dir"

# compile --json: the diagnostics as check --json writes them, whether the bundle was written,
# and nothing else on standard output.
"$jcfc" compile --json --no-cache "$root/tests/jcf/bad/out_of_range.json" "$root/configs/education.json" \
  -o /tmp/jcfc_cli_dir.$$ >/tmp/jcfc_cli_cjson.$$ 2>/dev/null
python3 - /tmp/jcfc_cli_cjson.$$ <<'PY' || fail=1
import json, sys
files = json.load(open(sys.argv[1]))["files"]
assert [(f["valid"], f["written"]) for f in files] == [(False, False), (True, True)], files
d = files[0]["diagnostics"][0]
assert set(d) == {"severity", "file", "line", "column", "pointer", "message", "fix"}, d
assert d["pointer"] == "/camera/bgcolor/2" and files[1]["diagnostics"][0]["severity"] == "warning"
print("ok: compile --json output")
PY
rm -rf /tmp/jcfc_cli_dir.$$ /tmp/jcfc_cli_cjson.$$ /tmp/jcfc_cli_err.$$

# --json is valid JSON with the documented fields.
"$jcfc" check --json --summary "$root/configs/education.json" "$root/tests/jcf/bad/out_of_range.json" >/tmp/jcfc_cli_json.$$
python3 - /tmp/jcfc_cli_json.$$ <<'PY' || fail=1
import json, sys
doc = json.load(open(sys.argv[1]))
files = doc["files"]
assert [f["valid"] for f in files] == [True, False], files
assert "model" in files[0] and "model" not in files[1]
d = files[1]["diagnostics"][0]
assert set(d) == {"severity", "file", "line", "column", "pointer", "message", "fix"}, d
assert d["severity"] == "error" and d["line"] == 2 and d["pointer"] == "/camera/bgcolor/2", d
w = files[0]["diagnostics"][0]
assert w["severity"] == "warning" and w["pointer"] == "/shaders/1/name", w
print("ok: --json output")
PY
# Help documents every command.
for word in check --json --summary --warnings-as-errors "Exit status"; do
  "$jcfc" --help | grep -q -- "$word" || { echo "FAIL: --help lacks $word"; fail=1; }
done
rm -f /tmp/jcfc_cli_out.$$ /tmp/jcfc_cli_json.$$
exit $fail
