#!/usr/bin/env bash
# The whole test suite, from a fresh clone, in release mode: the system packages, the
# Python hosts in .venv, the FMUs for every platform (scripts/fmu-all-platforms.sh), then
# both tiers in one cargo run: the fast tier (the railride crate's unit, integration and
# doc tests, the fuzzer at the README's 100,000 sequences; fmu-build's drift tests) and
# the hosts tier (hosts/: the packaged FMUs in fmpy, the fmi crate and C hosts under
# valgrind, the C hosts under wine and qemu, the cross-check, the examples), then the
# library's unit tests built for win64 and aarch64-linux and run under wine and qemu.
# docs/testing.md.
# Needs python3 (venv) and gcc; valgrind, binutils, g++ and libclang are installed by
# scripts/system-deps.sh when missing, the cross toolchains, wine and qemu by
# scripts/platform-deps.sh.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/system-deps.sh
python_venv=".venv"
if [ ! -x "$python_venv/bin/python" ]; then
    python3 -m venv "$python_venv"
fi
"$python_venv/bin/python" -m pip install --quiet --disable-pip-version-check -r hosts/tests/python/requirements.txt
export RAILRIDE_PYTHON="$PWD/$python_venv/bin/python"
# The hosts tier loads target/fmu/*.fmu: build and validate them first.
scripts/fmu-all-platforms.sh
# Plain `cargo test` fuzzes 2,000 call sequences; the README's figure is 100,000.
export RAILRIDE_FUZZ_CASES="${RAILRIDE_FUZZ_CASES:-100000}"
# Plain `cargo test` checks a 10 minute ride's memory against a 10 s one's; here an hour's
# (about 4 s in release, 90 MB of ride.csv in the temporary directory, deleted after).
export RAILRIDE_RIDE_RSS_LONG_S="${RAILRIDE_RIDE_RSS_LONG_S:-3600}"
cargo test --workspace --release "$@"
# The library's unit tests on the other platforms (the std built for win64 is reused).
cargo run --release -q -p fmu-build -- test-lib win64
cargo run --release -q -p fmu-build -- test-lib aarch64-linux
