#!/usr/bin/env bash
# ctest web_pixel_agreement: builds the runtime for the browser (scripts/build-web), then
# pixel_agreement.mjs renders the contact sheet in chromium-headless-shell and with jcf-render
# and compares them (docs/runtime.md "In the browser (WebGL 2)").
#   web_test.sh JCF_RENDER REPO_ROOT OUT_DIR
set -euo pipefail
jcf_render=$1 root=$2 out=$3
export PATH="/usr/bin:$PATH"
export NODE_PATH="${NODE_PATH:-/usr/share/nodejs}"
# Skipped (ctest SKIP_RETURN_CODE 77) only without the two tools the web build is about.
if ! command -v emcc >/dev/null; then
  echo "SKIP: emcc not found, the web build is not tested (scripts/install-deps installs emscripten)"
  exit 77
fi
if ! chromium=$(command -v chromium-headless-shell); then
  echo "SKIP: chromium-headless-shell not found, the web build is not tested" \
    "(scripts/install-deps installs it)"
  exit 77
fi
for tool in npm obabel; do
  command -v "$tool" >/dev/null || { echo "web_test: $tool not found; run scripts/install-deps" >&2; exit 1; }
done
"$root/scripts/build-web"
# playwright-core and pngjs, pinned by the committed package-lock.json, in tests/web/node_modules.
lock="$root/tests/web/package-lock.json" installed="$root/tests/web/node_modules/.package-lock.json"
if [[ ! -f $installed || $lock -nt $installed ]]; then
  (cd "$root/tests/web" && npm ci --no-audit --no-fund --loglevel=error)
fi
mkdir -p "$out"
node "$root/tests/web/pixel_agreement.mjs" --root "$root" --web "$root/build-web/web" \
  --jcf-render "$jcf_render" --out "$out" --chromium "$chromium"
