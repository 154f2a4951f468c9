#!/usr/bin/env bash
# The variant cache as a build system meets it: a warm run reuses every program and writes the
# same bytes as an uncached one; one changed property recompiles only the programs it reaches;
# a corrupt entry is rebuilt; concurrent jcfc runs share one cache; several configs compile in
# one call (docs/compiler.md, "The variant cache").
set -u
jcfc=$1 root=$2
source "$(dirname "$0")/test_lib.sh"
cache="$work/cache"
ad="$root/configs/advertisement.json"
run() { "$jcfc" compile "$@" --cache-dir "$cache" --verbose -j 2; }

"$jcfc" compile "$ad" -o "$work/plain.bundle" --report "$work/plain.json" --no-cache >/dev/null 2>&1
check "--no-cache compiles" "[[ $? -eq 0 ]]"
run "$ad" -o "$work/cold.bundle" --report "$work/cold.json" >"$work/cold.txt" 2>&1
check "cold run exits 0" "[[ $? -eq 0 ]]"
check "cold run compiles every program" "! grep -q 'from the cache' '$work/cold.txt' && grep -q 'program atom.advert: compiled' '$work/cold.txt'"
check "cold run stores what it compiled" "grep -Eq 'variant cache .*: 0 read, [1-9][0-9]* not there, [1-9][0-9]* stored' '$work/cold.txt'"
run "$ad" -o "$work/warm.bundle" --report "$work/warm.json" >"$work/warm.txt" 2>&1
check "warm run exits 0" "[[ $? -eq 0 ]]"
check "warm run reads every program from the cache" "! grep -q ': compiled' '$work/warm.txt' && grep -q 'program atom.advert: from the cache' '$work/warm.txt'"
check "warm run stores nothing" "grep -q ' 0 not there, 0 stored' '$work/warm.txt'"
check "cold, warm and uncached bundles are byte-identical" "cmp -s '$work/plain.bundle' '$work/cold.bundle' && cmp -s '$work/plain.bundle' '$work/warm.bundle'"
check "cold, warm and uncached reports are byte-identical" "cmp -s '$work/plain.json' '$work/cold.json' && cmp -s '$work/plain.json' '$work/warm.json'"

# One property of one post effect: only that effect's programs are rebuilt.
python3 - "$ad" "$work/ad_dof.json" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
for s in d["shaders"]:
    if s["name"] == "dof":
        s["properties"]["layers"] = [[0, 0, 0.6, 0.9]]
json.dump(d, open(sys.argv[2], "w"), indent=2)
PY
run "$work/ad_dof.json" -o "$work/dof.bundle" >"$work/dof.txt" 2>&1
check "edited config compiles" "[[ $? -eq 0 ]]"
check "the surfaces and SSAO come from the cache" "grep -q 'program atom.advert: from the cache' '$work/dof.txt' && grep -q 'program ssao.occlusion: from the cache' '$work/dof.txt'"
check "only depth-of-field programs are rebuilt" "! grep ': compiled' '$work/dof.txt' | grep -qv 'program dof\.' && grep -q 'program dof\..*: compiled' '$work/dof.txt'"

# A corrupt entry: detected by its checksum, said, rebuilt, and the output unchanged. A cache of
# this config alone, so that every program entry is one the next run reads.
cache="$work/cache_ad"
run "$ad" -o "$work/fill.bundle" >/dev/null 2>&1
# Three whole-program entries (their key starts at byte 16), which a warm run is sure to read.
python3 - "$cache" <<'PY'
import os, sys
entries = sorted(os.path.join(d, f) for d, _, files in os.walk(sys.argv[1]) for f in files)
programs = [e for e in entries if open(e, "rb").read(24)[16:24] == b"program\n"][:3]
for e in programs:
    os.truncate(e, os.path.getsize(e) - 7)
print("truncated", len(programs), "program entries")
PY
run "$ad" -o "$work/repaired.bundle" >"$work/repaired.txt" 2>&1
check "a corrupt entry does not fail the compile" "[[ $? -eq 0 ]]"
check "a corrupt entry is reported" "grep -q 'warning: cache entry .* is corrupt' '$work/repaired.txt'"
check "a corrupt entry is rebuilt" "grep -q ' 3 corrupt (rebuilt)' '$work/repaired.txt' && cmp -s '$work/plain.bundle' '$work/repaired.bundle'"
run "$ad" -o "$work/again.bundle" >"$work/again.txt" 2>&1
check "the rebuilt entries are whole again" "! grep -q corrupt '$work/again.txt' || grep -q ' 0 corrupt' '$work/again.txt'"

# Two processes on one empty cache: both complete, neither sees a torn entry.
"$jcfc" compile "$ad" -o "$work/p1.bundle" --cache-dir "$work/shared" -j 1 >"$work/p1.txt" 2>&1 &
"$jcfc" compile "$ad" -o "$work/p2.bundle" --cache-dir "$work/shared" -j 1 >"$work/p2.txt" 2>&1
wait $!
check "concurrent runs on one cache agree" "cmp -s '$work/plain.bundle' '$work/p1.bundle' && cmp -s '$work/plain.bundle' '$work/p2.bundle'"
check "concurrent runs see no corrupt entry" "! grep -q 'warning:' '$work/p1.txt' '$work/p2.txt'"

# An unwritable cache location warns and compiles.
touch "$work/not_a_dir"
"$jcfc" compile "$ad" -o "$work/nodir.bundle" --cache-dir "$work/not_a_dir" >"$work/nodir.txt" 2>&1
check "an unwritable cache only warns" "[[ $? -eq 0 ]] && grep -q 'cannot be written' '$work/nodir.txt' && cmp -s '$work/plain.bundle' '$work/nodir.bundle'"
"$jcfc" compile "$ad" -o "$work/x.bundle" --cache-dir "$cache" --no-cache >/dev/null 2>&1
check "--cache-dir with --no-cache is a usage error" "[[ $? -eq 2 ]]"
"$jcfc" compile "$ad" -o "$work/x.bundle" --cache-size 0 >/dev/null 2>&1
check "--cache-size 0 is a usage error" "[[ $? -eq 2 ]]"

# Several configs in one call: DIR/STEM.bundle and reports, the same bytes as one at a time.
configs=("$root"/configs/{advertisement,education,scientific,future}.json)
run "${configs[@]}" -o "$work/all" --report "$work/x.md" >"$work/all.txt" 2>&1
check "several configs compile in one call" "[[ $? -eq 0 ]]"
for c in advertisement education scientific future; do
  "$jcfc" compile "$root/configs/$c.json" -o "$work/$c.single.bundle" --no-cache >/dev/null 2>&1
  check "$c.bundle equals its single compile" "cmp -s '$work/all/$c.bundle' '$work/$c.single.bundle'"
  check "$c.report.md is written" "[[ -s '$work/all/$c.report.md' ]]"
done
mkdir -p "$work/other"
cp "$ad" "$work/other/advertisement.json"
"$jcfc" compile "$ad" "$work/other/advertisement.json" -o "$work/clash" >"$work/clash.txt" 2>&1
check "two configs with one stem are a usage error" "[[ $? -eq 2 ]] && grep -q 'would both write advertisement.bundle' '$work/clash.txt'"
"$jcfc" compile "${configs[@]}" -o "$work/plain.bundle" >"$work/file.txt" 2>&1
check "several configs with -o FILE are a usage error" "[[ $? -eq 2 ]] && grep -q 'names a directory' '$work/file.txt'"
"$jcfc" compile "${configs[0]}" "$root/tests/jcf/bad/out_of_range.json" -o "$work/mixed" >"$work/mixed.txt" 2>&1
check "one bad config fails the call and the good one is written" "[[ $? -eq 1 && -s '$work/mixed/advertisement.bundle' && ! -e '$work/mixed/out_of_range.bundle' ]]"
exit $fail
