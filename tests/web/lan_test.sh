#!/usr/bin/env bash
# ctest jcfc_serve_lan: `jcfc serve --lan` inside a network namespace this test makes itself
# (unshare --net, as root): its only interface is loopback, carrying 10.77.0.1/24 as the "LAN"
# address, so no test traffic reaches this machine's real interfaces or any other host.
# lan_preview.mjs then checks the token, the QR code, the page in Chromium and the frame time.
#   lan_test.sh JCFC REPO_ROOT OUT_DIR
set -euo pipefail
jcfc=$1 root=$2 out=$3
source "$root/tests/web/web_lib.sh"
if ! unshare --net true 2>/dev/null; then
  echo "SKIP: cannot make a network namespace (unshare --net needs root); --lan is not tested"
  exit 77
fi
command -v zbarimg >/dev/null || { echo "lan_test: zbarimg not found; run scripts/install-deps" >&2; exit 1; }
command -v ip >/dev/null || { echo "lan_test: ip not found; run scripts/install-deps" >&2; exit 1; }
web_test_setup lan_test "jcfc serve --lan"
mkdir -p "$out"
exec unshare --net -- bash -c '
  set -euo pipefail
  ip link set lo up
  ip addr add 10.77.0.1/24 dev lo
  exec node "$0"/tests/web/lan_preview.mjs --jcfc "$1" --root "$0" --web "$0/build-web/web" \
    --out "$2" --chromium "$3" --address 10.77.0.1' "$root" "$jcfc" "$out" "$chromium"
