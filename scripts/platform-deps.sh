#!/usr/bin/env bash
# What the cross-platform build and tests need on a Debian 12 (bookworm) x86_64 machine,
# installed with apt-get only where missing (run it twice: the second run installs nothing):
#
#   rustc-web, cargo-web, rust-web-src   Debian's Rust (/usr/bin/rustc, /usr/bin/cargo) with
#                                        the std sources that `cargo -Z build-std` compiles
#                                        for x86_64-pc-windows-gnu (no rustup target offline)
#   gcc-mingw-w64-x86-64                 linker and C compiler for win64 (x86_64-w64-mingw32-*)
#   gcc-aarch64-linux-gnu,               linker, C compiler and glibc for aarch64-linux
#   libc6-dev-arm64-cross
#   wine                                 runs the win64 C hosts and unit tests
#   qemu-user                            runs the aarch64 C hosts and unit tests
#
# and Debian's prebuilt std for aarch64 (libstd-rust-web-dev:arm64 of exactly rustc-web's
# version), fetched with `apt-get download` and unpacked with `dpkg-deb -x` into a private
# sysroot, target/sysroot/aarch64 (fmu-build passes its usr/ as --sysroot), instead of
# installed: installing it would pull in LLVM and more for arm64. That needs arm64
# package lists (`dpkg --add-architecture arm64`); nothing of arm64 is installed into
# the system.
set -euo pipefail
cd "$(dirname "$0")/.."
sysroot="${CARGO_TARGET_DIR:-$PWD/target}/sysroot/aarch64"
apt_get() {
    DEBIAN_FRONTEND=noninteractive apt-get -o DPkg::Lock::Timeout=900 "$@"
}
need_root() {
    if [ "$(id -u)" -ne 0 ]; then
        echo "error: not root; as root run: $*" >&2
        exit 1
    fi
}
updated=0
update_once() {
    if [ "$updated" -eq 0 ]; then
        echo "apt-get update"
        apt_get update -qq
        updated=1
    fi
}

need=()
[ -x /usr/bin/rustc ] || need+=(rustc-web)
[ -x /usr/bin/cargo ] || need+=(cargo-web)
[ -d /usr/lib/rustlib/src/rust/library/std ] || need+=(rust-web-src)
command -v x86_64-w64-mingw32-gcc >/dev/null 2>&1 || need+=(gcc-mingw-w64-x86-64)
command -v x86_64-w64-mingw32-objdump >/dev/null 2>&1 || need+=(binutils-mingw-w64-x86-64)
command -v aarch64-linux-gnu-gcc >/dev/null 2>&1 || need+=(gcc-aarch64-linux-gnu)
[ -e /usr/aarch64-linux-gnu/lib/ld-linux-aarch64.so.1 ] || need+=(libc6-dev-arm64-cross)
command -v wine >/dev/null 2>&1 || need+=(wine)
command -v qemu-aarch64 >/dev/null 2>&1 || need+=(qemu-user)
if [ ${#need[@]} -gt 0 ]; then
    echo "installing system packages: ${need[*]}"
    need_root "apt-get install ${need[*]}"
    update_once
    apt_get install -y -qq --no-install-recommends "${need[@]}" >/dev/null
fi

# The aarch64 std must come from the same Debian build as /usr/bin/rustc.
version="$(dpkg-query -W -f='${Version}' rustc-web)"
stamp="$sysroot/.libstd-rust-web-dev-arm64"
if [ "$(cat "$stamp" 2>/dev/null || true)" != "$version" ]; then
    if ! dpkg --print-foreign-architectures | grep -qx arm64; then
        echo "dpkg --add-architecture arm64 (package lists only; nothing of arm64 is installed)"
        need_root "dpkg --add-architecture arm64"
        dpkg --add-architecture arm64
        updated=0
    fi
    if ! apt-cache show "libstd-rust-web-dev:arm64=$version" >/dev/null 2>&1; then
        update_once
    fi
    download="$(mktemp -d)"
    chmod 755 "$download" # apt downloads as _apt
    echo "downloading libstd-rust-web-dev:arm64=$version into the private sysroot $sysroot"
    (cd "$download" && apt_get download -qq "libstd-rust-web-dev:arm64=$version")
    rm -rf "$sysroot"
    mkdir -p "$sysroot"
    dpkg-deb -x "$download"/libstd-rust-web-dev_*_arm64.deb "$sysroot"
    rm -rf "$download"
    echo "$version" >"$stamp"
fi
if ! compgen -G "$sysroot/usr/lib/rustlib/aarch64-unknown-linux-gnu/lib/libstd-*.rlib" >/dev/null; then
    echo "error: $sysroot has no aarch64 std (libstd-rust-web-dev:arm64 $version)" >&2
    exit 1
fi
echo "platform-deps: cross toolchains present; aarch64 std $(cat "$stamp") in $sysroot"
