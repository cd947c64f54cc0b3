#!/usr/bin/env bash
# System packages the host tests need and a fresh machine may lack: valgrind (C host
# under memcheck), binutils (nm -D symbol check), g++ (the C++ example) and libclang (bindgen, for the `fmi`
# crate that serves as the Rust FMI host). Installs only what is missing, with apt-get.
set -euo pipefail
need=()
command -v valgrind >/dev/null 2>&1 || need+=(valgrind)
command -v nm >/dev/null 2>&1 || need+=(binutils)
command -v g++ >/dev/null 2>&1 || need+=(g++)
if ! compgen -G "/usr/lib/llvm-*/lib/libclang*.so*" >/dev/null \
    && ! compgen -G "/usr/lib/x86_64-linux-gnu/libclang*.so*" >/dev/null; then
    need+=(libclang1-14 libclang-common-14-dev)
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
