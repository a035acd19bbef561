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
port="$(python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')"
python3 -m http.server --bind 127.0.0.1 --directory dist/web "$port" >dist/web-server.log 2>&1 &
server=$!
trap 'kill "$server" 2>/dev/null || true' EXIT
for _ in $(seq 50); do
    python3 -c "import urllib.request; urllib.request.urlopen('http://127.0.0.1:$port/index.html', timeout=1)" 2>/dev/null && break
    sleep 0.2
done
node tests/web/bench.mjs "http://127.0.0.1:$port/index.html" "$preset" "$runs"
