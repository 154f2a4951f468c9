#!/usr/bin/env bash
# generated/ is committed; recompiling configs/ must reproduce it byte for byte (bundles are
# deterministic). After an intended change: scripts/compile-configs generated && commit.
set -eu
jcfc=$1 root=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
JCFC=$jcfc "$root/scripts/compile-configs" "$work" >/dev/null 2>&1
status=0
for f in "$work"/*; do
  name=$(basename "$f")
  if ! cmp -s "$f" "$root/generated/$name"; then
    echo "FAIL: generated/$name differs from a fresh compile (run scripts/compile-configs generated)"
    status=1
  else
    echo "ok: generated/$name"
  fi
done
exit $status
