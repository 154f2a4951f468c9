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
