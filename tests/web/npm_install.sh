#!/usr/bin/env bash
# The browser tests' npm packages (playwright-core, pngjs), pinned by package-lock.json, into
# tests/web/node_modules; nothing to do when they are installed from the current lock file.
set -euo pipefail
cd "$(dirname "$0")"
if [[ ! -f node_modules/.package-lock.json || package-lock.json -nt node_modules/.package-lock.json ]]; then
  npm ci --no-audit --no-fund --loglevel=error
fi
