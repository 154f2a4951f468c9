# Sourced by the CLI tests: a scratch directory $work removed at exit, and
# `check NAME CONDITION`, which prints ok/FAIL and sets $fail for the script's exit status.
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail=0
check() { if eval "$2"; then echo "ok: $1"; else echo "FAIL: $1"; fail=1; fi; }
