#!/usr/bin/env bash
# Builds the web explorer (wasm32) into a static folder, dist/web by default
# (or the folder given as $1): index.html, ringlab.js, ringlab_bg.wasm.
# Serve it with any web server, e.g. `python3 -m http.server -d dist/web 8080`.
# Installs the wasm32-unknown-unknown target and wasm-bindgen-cli (the
# version in Cargo.lock) when they are missing. No wasm-opt.
set -euo pipefail
cd "$(dirname "$0")/.."
out="${1:-dist/web}"
target_dir="${CARGO_TARGET_DIR:-target}"
if ! command -v cargo >/dev/null 2>&1 && [ -x "$HOME/.cargo/bin/cargo" ]; then
    export PATH="$HOME/.cargo/bin:$PATH"
fi
command -v cargo >/dev/null 2>&1 || { echo "build-web: cargo not found: install the Rust toolchain (rustup) first" >&2; exit 1; }

if ! rustc --print sysroot >/dev/null 2>&1 ||
    [ ! -d "$(rustc --print sysroot)/lib/rustlib/wasm32-unknown-unknown" ]; then
    command -v rustup >/dev/null 2>&1 || { echo "build-web: the wasm32-unknown-unknown target is missing and rustup is not there to add it" >&2; exit 1; }
    rustup target add wasm32-unknown-unknown
fi

# wasm-bindgen-cli must match the wasm-bindgen crate exactly.
wb_version="$(awk '$0 == "name = \"wasm-bindgen\"" { getline; gsub(/version = |"/, ""); print; exit }' Cargo.lock)"
[ -n "$wb_version" ] || { echo "build-web: no wasm-bindgen in Cargo.lock" >&2; exit 1; }
if [ "$(wasm-bindgen --version 2>/dev/null | awk '{print $2}')" != "$wb_version" ]; then
    echo "build-web: installing wasm-bindgen-cli $wb_version (a few minutes)"
    cargo install wasm-bindgen-cli --version "$wb_version"
fi

cargo build --release --target wasm32-unknown-unknown --bin ringlab
rm -rf "$out"
mkdir -p "$out"
wasm-bindgen --target web --no-typescript --out-dir "$out" \
    "$target_dir/wasm32-unknown-unknown/release/ringlab.wasm"
cp assets/web/* "$out/"
echo "build-web: wrote $out ($(du -sh "$out" | cut -f1)): serve it, e.g. python3 -m http.server -d $out 8080"
