#!/usr/bin/env bash
# The web build's CI test: builds dist/web (scripts/build-web.sh), installs
# what a fresh Debian 12 lacks (chromium via apt-get as root, playwright-core
# from tests/web/package-lock.json into tests/web/node_modules), serves
# dist/web on 127.0.0.1 and runs tests/web/smoke.mjs in headless Chromium:
# the default preset must run to the end with a moving progress bar, finite
# results and a non-blank canvas. The screenshot goes to
# dist/web-test/smoke.png. Exits non-zero with one message on any failure.
set -euo pipefail
cd "$(dirname "$0")/.."
step() { echo "web-test: $1 ($(date +%T))"; }
die() { echo "web-test FAILED: $1" >&2; exit 1; }

step "building the web version"
t=$SECONDS
scripts/build-web.sh dist/web || die "scripts/build-web.sh failed"
echo "web-test: build took $((SECONDS - t)) s"

if [ ! -x /usr/bin/chromium ]; then
    step "installing chromium"
    { [ "$(id -u)" -eq 0 ] && command -v apt-get >/dev/null 2>&1; } ||
        die "/usr/bin/chromium is missing (install Debian's chromium as root)"
    { apt-get update && DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends chromium; } ||
        die "apt-get install chromium failed"
fi
for tool in node npm python3; do
    command -v "$tool" >/dev/null 2>&1 || die "$tool is missing (Debian: apt-get install nodejs npm python3)"
done
if [ ! -f tests/web/node_modules/playwright-core/package.json ]; then
    step "installing playwright-core"
    (cd tests/web && npm ci --no-audit --no-fund) || die "npm ci in tests/web failed"
fi

step "serving dist/web on 127.0.0.1"
. scripts/serve-web.sh
echo "web-test: serving on port $port"

step "running tests/web/smoke.mjs"
t=$SECONDS
node tests/web/smoke.mjs "http://127.0.0.1:$port/index.html" dist/web-test/smoke.png ||
    die "the smoke test failed (see above; server log dist/web-server.log)"
echo "web-test: smoke test took $((SECONDS - t)) s"
echo "web-test: 1 passed, 0 failed"
