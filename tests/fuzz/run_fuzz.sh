#!/usr/bin/env bash
# Runs the libFuzzer target for a bounded time from the seed corpus (paper configs + golden bad
# inputs). New corpus entries go to the build tree; a finding fails the test and is kept as
# crash-* there for `jcf_fuzz crash-...` to reproduce.
set -eu
fuzzer=$1 root=$2 work=$3 seconds=${4:-60}
mkdir -p "$work/corpus" "$work/seeds"
cp "$root"/configs/*.json "$root"/tests/jcf/bad/*.json "$work/seeds/"
exec "$fuzzer" -max_total_time="$seconds" -max_len=8192 -timeout=10 -rss_limit_mb=2048 \
  -print_final_stats=1 -dict="$root/tests/fuzz/jcf.dict" -artifact_prefix="$work/" \
  "$work/corpus" "$work/seeds"
