#!/usr/bin/env bash
# Runs the molecule libFuzzer target for a bounded time from the seed corpus (tests/molecule/bad,
# tests/molecule/seeds, plus real files given after the duration). A finding fails the test and
# is kept as crash-* in the work directory for `molecule_fuzz crash-...` to reproduce.
set -eu
fuzzer=$1 dir=$2 work=$3 seconds=${4:-30}
shift 4 || true
mkdir -p "$work/corpus" "$work/seeds"
find "$dir/bad" "$dir/seeds" -type f ! -name expected.txt -exec cp {} "$work/seeds/" \;
for f in "$@"; do [[ -f $f ]] && cp "$f" "$work/seeds/"; done
exec "$fuzzer" -max_total_time="$seconds" -max_len=16384 -timeout=10 -rss_limit_mb=2048 \
  -print_final_stats=1 -artifact_prefix="$work/" "$work/corpus" "$work/seeds"
