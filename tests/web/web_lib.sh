# Sourced by the browser tests: `web_test_setup NAME WHAT` exits 77 (ctest SKIP_RETURN_CODE)
# only without the two tools the web build is about, builds the page (scripts/build-web),
# installs the pinned npm packages (playwright-core, pngjs: package-lock.json, in
# tests/web/node_modules) and sets $chromium. Needs $root.
export PATH="/usr/bin:$PATH"
export NODE_PATH="${NODE_PATH:-/usr/share/nodejs}"

web_test_setup() {
  local name=$1 what=$2
  if ! command -v emcc >/dev/null; then
    echo "SKIP: emcc not found, $what is not tested (scripts/install-deps installs emscripten)"
    exit 77
  fi
  if ! chromium=$(command -v chromium-headless-shell); then
    echo "SKIP: chromium-headless-shell not found, $what is not tested" \
      "(scripts/install-deps installs it)"
    exit 77
  fi
  command -v npm >/dev/null || { echo "$name: npm not found; run scripts/install-deps" >&2; exit 1; }
  "$root/scripts/build-web"
  "$root/tests/web/npm_install.sh"
}
