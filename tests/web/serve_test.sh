#!/usr/bin/env bash
# ctest jcfc_serve_browser: builds the page (scripts/build-web), then serve_preview.mjs drives
# `jcfc serve`'s live preview in chromium-headless-shell (docs/compiler.md "Live preview").
#   serve_test.sh JCFC REPO_ROOT OUT_DIR
set -euo pipefail
jcfc=$1 root=$2 out=$3
export PATH="/usr/bin:$PATH"
export NODE_PATH="${NODE_PATH:-/usr/share/nodejs}"
# Skipped (ctest SKIP_RETURN_CODE 77) only without the two tools the web build is about.
if ! command -v emcc >/dev/null; then
  echo "SKIP: emcc not found, the preview page is not tested (scripts/install-deps installs emscripten)"
  exit 77
fi
if ! chromium=$(command -v chromium-headless-shell); then
  echo "SKIP: chromium-headless-shell not found, the preview page is not tested" \
    "(scripts/install-deps installs it)"
  exit 77
fi
command -v npm >/dev/null || { echo "serve_test: npm not found; run scripts/install-deps" >&2; exit 1; }
"$root/scripts/build-web"
lock="$root/tests/web/package-lock.json" installed="$root/tests/web/node_modules/.package-lock.json"
if [[ ! -f $installed || $lock -nt $installed ]]; then
  (cd "$root/tests/web" && npm ci --no-audit --no-fund --loglevel=error)
fi
mkdir -p "$out"
node "$root/tests/web/serve_preview.mjs" --jcfc "$jcfc" --root "$root" --web "$root/build-web/web" \
  --out "$out" --chromium "$chromium" --screenshot "$out/serve.png"
