#!/usr/bin/env bash
# ctest jcfc_serve_browser: builds the page (scripts/build-web), then serve_preview.mjs drives
# `jcfc serve`'s live preview in chromium-headless-shell (docs/compiler.md "Live preview"), and
# touch_preview.mjs drives it on an emulated phone (touch, pinch, layout).
#   serve_test.sh JCFC REPO_ROOT OUT_DIR
set -euo pipefail
jcfc=$1 root=$2 out=$3
source "$root/tests/web/web_lib.sh"
web_test_setup serve_test "the preview page"
mkdir -p "$out"
node "$root/tests/web/serve_preview.mjs" --jcfc "$jcfc" --root "$root" --web "$root/build-web/web" \
  --out "$out" --chromium "$chromium" --screenshot "$out/serve.png"
node "$root/tests/web/touch_preview.mjs" --jcfc "$jcfc" --root "$root" --web "$root/build-web/web" \
  --out "$out" --chromium "$chromium" --screenshot "$out/touch.png"
