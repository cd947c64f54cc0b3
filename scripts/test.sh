#!/usr/bin/env bash
# The whole test suite, from a fresh clone: Python hosts into .venv, the FMU, then every
# Rust test (unit, integration, host tests, doc tests) in release mode.
set -euo pipefail
cd "$(dirname "$0")/.."
python_venv=".venv"
if [ ! -x "$python_venv/bin/python" ]; then
    python3 -m venv "$python_venv"
fi
"$python_venv/bin/python" -m pip install --quiet --disable-pip-version-check -r tests/python/requirements.txt
export RAILRIDE_PYTHON="$PWD/$python_venv/bin/python"
cargo test --workspace --release "$@"
