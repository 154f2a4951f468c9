#!/usr/bin/env bash
# Runs the bundle libFuzzer target for a bounded time from the seed corpus that
# bundle_seed_writer wrote. New corpus entries stay in the build tree; a finding fails the test
# and is kept as crash-* there for `bundle_fuzz crash-...` to reproduce.
set -eu
fuzzer=$1 seeds=$2 work=$3 dict=$4 seconds=${5:-30}
mkdir -p "$work/corpus"
exec "$fuzzer" -max_total_time="$seconds" -max_len=16384 -timeout=10 -rss_limit_mb=2048 \
  -print_final_stats=1 -dict="$dict" -artifact_prefix="$work/" "$work/corpus" "$seeds"
