#!/usr/bin/env bash
# Builds both FMUs for every platform: installs what is missing (scripts/platform-deps.sh:
# Debian's Rust and std sources, MinGW-w64, the aarch64 cross gcc and glibc, wine, qemu;
# the arm64 std into a private sysroot), then builds the library for x86_64-linux,
# x86_64-windows and aarch64-linux and packages target/fmu/railride.fmu (FMI 2.0) with
# binaries/linux64/railride.so and binaries/win64/railride.dll (FMI 2.0 has no aarch64
# platform) and target/fmu/railride-fmi3.fmu (FMI 3.0) with binaries/x86_64-linux,
# binaries/x86_64-windows and binaries/aarch64-linux. Each platform's build record goes
# into the FMUs' documentation/build-info.txt.
#
# Needs root for apt-get the first time; run it again and it installs nothing.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/platform-deps.sh
cargo run --release -p fmu-build -- --all-platforms
