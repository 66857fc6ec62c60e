#!/usr/bin/env bash
# The whole test suite, Rust and Python, from one release build:
#   1. every Rust target of the workspace (tests, examples, benches, the CLI and the
#      Python extension) in one cargo invocation, so that nothing is built twice;
#   2. the Rust tests;
#   3. the Python bindings' tests (python/tests) with pytest, against the extension
#      just built. numpy and pytest come from PyPI into target/pyenv (once);
#   4. the viewer (viewer/ci.sh): npm ci, the bundle rebuilt and compared with the
#      committed one, and the browser tests in headless Chromium against the binary
#      just built. Screenshots are kept in target/viewer-test/screenshots.
# Needs a Rust toolchain with gcc (for the crates that build C), Python >= 3.9 with venv
# and pip, node/npm and Chromium. Missing system packages (gcc, python3-venv, npm,
# chromium) are installed with apt, after a refresh of the package lists
# (tools/ensure-package.sh).
set -euo pipefail
cd "$(dirname "$0")"
. tools/ensure-package.sh
ensure_package gcc "the C compiler that cargo's build scripts call" command -v gcc
cargo build --workspace --release --all-targets
cargo test --workspace --release
python=${PYTHON:-python3}
ensure_package python3-venv "a virtual environment for the Python tests" \
    "$python" -c 'import venv, ensurepip'
if [ ! -x target/pyenv/bin/python ]; then
    "$python" -m venv target/pyenv
    target/pyenv/bin/pip install --quiet --disable-pip-version-check numpy pytest
fi
mkdir -p target/python
cp target/release/libneedlesteer_py.so target/python/needlesteer.abi3.so
PYTHONPATH=target/python NEEDLESTEER_BIN=target/release/needlesteer \
    target/pyenv/bin/python -m pytest -q -p no:cacheprovider python/tests
NEEDLESTEER_BIN="$PWD/target/release/needlesteer" viewer/ci.sh
