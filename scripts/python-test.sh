#!/usr/bin/env bash
# The Python package's CI test: builds and installs it (`pip install .`,
# maturin from pyproject.toml) into a virtual environment with the test
# extras (pytest, pandas, dask[distributed]), then runs python/tests with
# the command line built by `cargo test --release` as the reference
# (RINGLAB_BIN). The wheel's crates compile into target/ (CARGO_TARGET_DIR),
# so the dependencies the main build compiled are reused.
#   scripts/python-test.sh [VENV_DIR]     (default target/python-venv)
set -euo pipefail
cd "$(dirname "$0")/.."
venv="$(realpath -m "${1:-target/python-venv}")"
step() { echo "python-test: $1 ($(date +%T))"; }
command -v python3 >/dev/null 2>&1 || { echo "python-test FAILED: python3 is missing" >&2; exit 1; }
if [ ! -x "$venv/bin/python" ]; then
    step "creating $venv"
    python3 -m venv "$venv"
fi
py="$venv/bin/python"
step "installing the test extras"
"$py" -m pip install -q --upgrade pip
"$py" -m pip install -q "maturin>=1.5,<2" "numpy>=1.21" "pandas>=1.3" "pytest>=7" "dask[distributed]>=2022.1" matplotlib
step "building and installing the package (pip install .)"
t=$SECONDS
CARGO_TARGET_DIR="$PWD/target" "$py" -m pip install -q .
echo "python-test: pip install . took $((SECONDS - t)) s"
export RINGLAB_BIN="${RINGLAB_BIN:-$PWD/target/release/ringlab}"
[ -x "$RINGLAB_BIN" ] || cargo build --release --bin ringlab
step "running python/tests"
# From outside the source tree, so that the installed package is tested.
(cd "$venv" && "$py" -m pytest -q -p no:cacheprovider "$OLDPWD/python/tests")
step "the example script"
(cd "$venv" && "$py" "$OLDPWD/examples/sweep_speed_distortion.py" --quick --out "$OLDPWD/target/example-sweep")
