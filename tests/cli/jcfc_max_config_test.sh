#!/usr/bin/env bash
# The costliest config the limits allow (every value at its maximum; it once took 108 s and
# more): compiles to its complete over-budget report at -j 2, with a fix for every OVER line,
# and identical reports at -j 1 and -j 2. The time it takes is a bench figure
# (bench/compile_bench.sh), not a test; ctest's TIMEOUT only guards against a hang.
set -u
jcfc=$1 root=$2
source "$(dirname "$0")/test_lib.sh"
config=$root/bench/configs/max_everything.json
for j in 1 2; do
  "$jcfc" compile "$config" -o "$work/max.bundle" -j $j --report "$work/max.j$j.md" \
    >"$work/out.j$j.txt" 2>"$work/err.j$j.txt"
  echo $? >"$work/rc.j$j"
done
check "over budget: exit 1 and no bundle" "[[ \$(cat '$work/rc.j2') -eq 1 && ! -e '$work/max.bundle' ]]"
over=$(grep -c ': error: .* over the ' "$work/err.j2.txt")
fixed=$(grep -c 'saves about' "$work/err.j2.txt")
check "every OVER line ($over) names a fix with its saving ($fixed)" "[[ $over -ge 10 && $over -eq $fixed ]]"
check "-j 1 and -j 2 give the same report" "cmp -s '$work/max.j1.md' '$work/max.j2.md'"
exit $fail
