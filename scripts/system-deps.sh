#!/usr/bin/env bash
# System packages the host tests need and a fresh machine may lack: valgrind (C host
# under memcheck), binutils (nm -D symbol checks), g++ (the C++ example) and libclang
# with its builtin headers (bindgen, for the `fmi` crate that serves as the Rust FMI
# host). Installs only what is missing, with apt-get.
#
# usage: scripts/system-deps.sh [--dry-run [--root DIR]]
#   --dry-run   print the packages it would install ("missing: ..."), install nothing
#   --root DIR  look for libclang under DIR (scripts/find-libclang.sh; for tests)
set -euo pipefail
here=$(dirname "$0")
dry_run=false
find_args=()
while [ $# -gt 0 ]; do
    case "$1" in
    --dry-run) dry_run=true ;;
    --root)
        find_args=(--root "${2:?--root needs a directory}")
        shift
        ;;
    *)
        echo "usage: $0 [--dry-run [--root DIR]]" >&2
        exit 64
        ;;
    esac
    shift
done

installed() {
    dpkg-query -W -f='${Status}' "$1" 2>/dev/null | grep -q "install ok installed"
}

need=()
command -v valgrind >/dev/null 2>&1 || need+=(valgrind)
command -v g++ >/dev/null 2>&1 || need+=(g++)
if ! command -v nm >/dev/null 2>&1; then
    # find-libclang.sh needs nm: with binutils missing, libclang is not checked either
    need+=(binutils libclang1-14 libclang-common-14-dev)
else
    # the libclang bindgen would load (libclang-cpp, which the image ships, is not it)
    status=0
    libclang=$("$here/find-libclang.sh" "${find_args[@]}") || status=$?
    case $status in
    0)
        # A Debian libclang1-N finds its builtin headers (stddef.h, which the FMI
        # headers include) only in libclang-common-N-dev; a libclang from elsewhere
        # brings its own.
        if package=$(dpkg-query -S "$(readlink -f "$libclang")" 2>/dev/null) &&
            [[ ${package%%:*} =~ ^libclang1-([0-9]+)$ ]] &&
            ! installed "libclang-common-${BASH_REMATCH[1]}-dev"; then
            need+=("libclang-common-${BASH_REMATCH[1]}-dev")
        fi
        ;;
    1) need+=(libclang1-14 libclang-common-14-dev) ;;
    2)
        echo "error: LIBCLANG_PATH=${LIBCLANG_PATH-} holds no libclang, and bindgen looks only there: unset it or point it at libclang.so.1" >&2
        exit 1
        ;;
    *)
        echo "error: scripts/find-libclang.sh failed ($status)" >&2
        exit 1
        ;;
    esac
fi
if $dry_run; then
    echo "missing: ${need[*]}"
    exit 0
fi
if [ ${#need[@]} -gt 0 ]; then
    echo "installing system packages: ${need[*]}"
    if [ "$(id -u)" -ne 0 ]; then
        echo "error: not root; install these packages first: ${need[*]}" >&2
        exit 1
    fi
    apt-get update -qq
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${need[@]}" >/dev/null
fi
