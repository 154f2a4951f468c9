#!/usr/bin/env bash
# molrender as a person runs it: a real molecule file + a committed bundle -> a PNG.
set -u
molrender=$1 root=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail=0
check() { if eval "$2"; then echo "ok: $1"; else echo "FAIL: $1"; fail=1; fi; }
c60=/usr/share/avogadro2/molecules/fullerenes/C60-buckminsterfullerene.cml
[[ -f $c60 ]] || { echo "FAIL: $c60 missing: run scripts/install-deps (libavogadro-data)"; exit 1; }

"$molrender" --bundle "$root/generated/education.bundle" --molecule "$c60" -o "$work/c60.png" \
  --size 64x48 --frames 2 --stats >"$work/out.txt" 2>&1
check "renders C60" "[[ $? -eq 0 ]]"
check "writes a PNG" "[[ \$(head -c 8 '$work/c60.png' | od -An -tx1 | tr -d ' \n') == 89504e470d0a1a0a ]]"
check "reports atoms and bonds" "grep -q '60 atoms, 90 bonds' '$work/out.txt'"
check "--stats prints per-pass times" "grep -q 'pass atom.hull' '$work/out.txt' && grep -q 'frame time' '$work/out.txt'"

"$molrender" --bundle "$root/generated/education.bundle" --molecule /nonexistent.xyz -o "$work/x.png" >/dev/null 2>"$work/e1.txt"
check "missing molecule exits 1" "[[ $? -eq 1 ]] && [[ ! -e '$work/x.png' ]]"
head -c 100 "$root/generated/education.bundle" >"$work/bad.bundle"
"$molrender" --bundle "$work/bad.bundle" --molecule "$c60" -o "$work/y.png" >/dev/null 2>"$work/e2.txt"
check "truncated bundle exits 1 with the reason" "[[ $? -eq 1 ]] && grep -q 'bad.bundle' '$work/e2.txt'"
"$molrender" --bundle "$root/generated/education.bundle" --molecule "$c60" -o "$work/z.png" --size 0x10 >/dev/null 2>&1
check "bad size is a usage error" "[[ $? -eq 2 ]]"
"$molrender" >/dev/null 2>&1
check "no arguments is a usage error" "[[ $? -eq 2 ]]"
exit $fail
