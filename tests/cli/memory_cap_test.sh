#!/usr/bin/env bash
# Hostile inputs under a 1 GiB address-space cap (ulimit -v), as a phone or a CI runner would
# impose one: each is refused with its own message and exit 1, never std::bad_alloc or an abort
# (exit 134), and never past 10 s. The sanitizer build cannot run under ulimit -v (its shadow
# memory reserves terabytes of address space), so it passes "skip".
set -u
jcfc=$1 jcf_render=$2 root=$3 mode=${4:-run}
if [[ $mode == skip ]]; then echo "skipped: ulimit -v and AddressSanitizer do not mix"; exit 0; fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail=0
# capped NAME EXPECTED_RC MESSAGE_REGEX COMMAND...: runs COMMAND under the cap and a 10 s limit.
capped() {
  local name=$1 want=$2 message=$3
  shift 3
  (ulimit -v 1048576; timeout 10 "$@") >"$work/out.txt" 2>&1
  local rc=$?
  if [[ $rc -eq $want ]] && grep -Eq "$message" "$work/out.txt"; then
    echo "ok: $name"
  else
    echo "FAIL: $name (exit $rc, want $want and /$message/):"
    head -5 "$work/out.txt"
    fail=1
  fi
}

truncate -s 300M "$work/huge.json"
capped "a 300 MB config is refused by size (check)" 1 "more than the 4194304 allowed" \
  "$jcfc" check "$work/huge.json"
capped "a 300 MB config is refused by size (compile)" 1 "more than the 4194304 allowed" \
  "$jcfc" compile "$work/huge.json" -o "$work/huge.bundle"
capped "a 300 MB profile is a usage error by size" 2 "more than the 1048576 allowed" \
  "$jcfc" compile "$root/configs/education.json" -o "$work/e.bundle" --profile "$work/huge.json"

# 27,000 caesium atoms 0.41 A apart: once 13 million bonds and 3.3 GB, then out of memory.
python3 - "$work" <<'PY'
import sys
work = sys.argv[1]
n = 30
with open(f"{work}/dense.xyz", "w") as f:
    f.write(f"{n ** 3}\ndense caesium\n")
    for i in range(n):
        for j in range(n):
            for k in range(n):
                f.write(f"Cs {i * 0.41:.2f} {j * 0.41:.2f} {k * 0.41:.2f}\n")
with open(f"{work}/coincident.xyz", "w") as f:
    f.write("200000\ncoincident copies\n" + "C 1 2 3\n" * 200000)
PY
bundle=$root/generated/education.bundle
capped "a dense molecule is refused naming the cube" 1 "dense.xyz: bonds cannot be perceived: [0-9]+ atoms lie in one" \
  "$jcf_render" --bundle "$bundle" --molecule "$work/dense.xyz" -o "$work/d.png"
capped "200,000 coincident atoms are refused" 1 "200000 atoms lie in one" \
  "$jcf_render" --bundle "$bundle" --molecule "$work/coincident.xyz" -o "$work/c.png"
capped "an ordinary render fits under the cap" 0 "60 atoms, 90 bonds" \
  "$jcf_render" --bundle "$bundle" --molecule \
  /usr/share/avogadro2/molecules/fullerenes/C60-buckminsterfullerene.cml -o "$work/c60.png" \
  --size 64x48
[[ ! -e $work/d.png && ! -e $work/c.png && ! -e $work/huge.bundle ]] ||
  { echo "FAIL: a refused input left an output"; fail=1; }
exit $fail
