#!/usr/bin/env bash
# The whole test suite, from a fresh clone: Python hosts into .venv, the FMU, then every
# Rust test (unit, integration, host tests, doc tests) in release mode.
# Needs python3 (venv) and gcc; valgrind, binutils and libclang are installed by
# scripts/system-deps.sh when missing.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/system-deps.sh
python_venv=".venv"
if [ ! -x "$python_venv/bin/python" ]; then
    python3 -m venv "$python_venv"
fi
"$python_venv/bin/python" -m pip install --quiet --disable-pip-version-check -r tests/python/requirements.txt
export RAILRIDE_PYTHON="$PWD/$python_venv/bin/python"
# The host tests load target/fmu/railride.fmu: build and validate it first.
cargo run --release -p fmu-build
cargo test --workspace --release "$@"
