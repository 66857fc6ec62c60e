#!/usr/bin/env bash
# The viewer's part of the test suite: install the locked npm packages, build the bundle,
# check that it matches the committed one (which the needlesteer binary embeds), and run
# the browser tests against the release binary. Needs node/npm and Chromium
# (/usr/bin/chromium, or CHROMIUM=path); both are installed with apt when missing.
set -euo pipefail
cd "$(dirname "$0")"
. ../tools/ensure-package.sh
if [ -z "${CHROMIUM:-}" ]; then
    ensure_package chromium "headless Chromium for the viewer's browser tests" command -v chromium
fi
ensure_package npm "node and npm build the viewer's bundle" command -v npm
npm ci --no-audit --no-fund --loglevel=error
npm run build --silent
if ! cmp -s dist/viewer.js ../crates/needlesteer-experiments/assets/viewer.js; then
    echo "viewer: the committed bundle differs from a fresh build of viewer/:" >&2
    echo "  (cd viewer && npm run build) && cp viewer/dist/viewer.js crates/needlesteer-experiments/assets/viewer.js" >&2
    exit 1
fi
NEEDLESTEER_BIN="${NEEDLESTEER_BIN:-$PWD/../target/release/needlesteer}" node test/browser.mjs
