#!/usr/bin/env bash
# ctest web_pixel_agreement: builds the runtime for the browser (scripts/build-web), then
# pixel_agreement.mjs renders the contact sheet in chromium-headless-shell and with jcf-render
# and compares them (docs/runtime.md "In the browser (WebGL 2)").
#   web_test.sh JCF_RENDER REPO_ROOT OUT_DIR
set -euo pipefail
jcf_render=$1 root=$2 out=$3
source "$root/tests/web/web_lib.sh"
web_test_setup web_test "the web build"
command -v obabel >/dev/null || { echo "web_test: obabel not found; run scripts/install-deps" >&2; exit 1; }
mkdir -p "$out/single"
# The paper configs single-sampled as well: MSAA's sample positions and coverage masks are the
# implementation's (ES 3.0 leaves them open), so only these must agree pixel by pixel.
jcfc="$(dirname "$jcf_render")/jcfc"
for config in "$root"/configs/*.json; do
  name=$(basename "$config" .json)
  sed 's/"camera": {/"camera": { "msaa": 1,/' "$config" >"$out/single/$name.json"
  "$jcfc" compile "$out/single/$name.json" -o "$out/single/$name.bundle" --quiet \
    --profile mid-range >/dev/null
done
node "$root/tests/web/pixel_agreement.mjs" --root "$root" --web "$root/build-web/web" \
  --jcf-render "$jcf_render" --out "$out" --chromium "$chromium" --single "$out/single"
