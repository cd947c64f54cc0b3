#!/usr/bin/env bash
# Builds the FMU for every platform: installs what is missing (scripts/platform-deps.sh:
# Debian's Rust and std sources, MinGW-w64, the aarch64 cross gcc and glibc, wine, qemu;
# the arm64 std into a private sysroot), then builds the library for x86_64-linux,
# x86_64-windows and aarch64-linux and packages target/fmu/railride.fmu with
# binaries/linux64/railride.so and binaries/win64/railride.dll. The aarch64 library
# waits in target/fmu/platforms/aarch64-linux/ for the FMI 3.0 FMU (FMI 2.0 has no
# aarch64 platform). Each platform's build record goes into the FMU's
# documentation/build-info.txt.
#
# Needs root for apt-get the first time; run it again and it installs nothing.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/platform-deps.sh
cargo run --release -p fmu-build -- --all-platforms
