#!/usr/bin/env bash
# The browser's per-cycle time: builds dist/web (scripts/build-web.sh),
# serves it on 127.0.0.1 and runs tests/web/bench.mjs in headless Chromium
# on a shipped preset (default: the distorted motored one).
#   scripts/web-bench.sh [PRESET] [RUNS]
# Needs what scripts/web-test.sh installs (chromium, playwright-core).
set -euo pipefail
cd "$(dirname "$0")/.."
preset="${1:-crf450r_motored_distorted.toml}"
runs="${2:-2}"
scripts/build-web.sh dist/web >/dev/null
. scripts/serve-web.sh
node tests/web/bench.mjs "http://127.0.0.1:$port/index.html" "$preset" "$runs"
