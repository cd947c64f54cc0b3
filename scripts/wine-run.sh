#!/usr/bin/env bash
# Runs a win64 program under wine: the runner of `cargo test --target
# x86_64-pc-windows-gnu` (fmu-build test-lib) and of the win64 C host tests.
#
# - A private prefix, target/wine/prefix (WINEPREFIX), made on first use.
# - Wine 8.0 lacks bcryptprimitives.dll, from which Rust's std imports ProcessPrng: a
#   test-only shim (hosts/tests/c/bcryptprimitives.c, forwarding to BCryptGenRandom) is built
#   into target/wine/shim/ and found through WINEPATH. It is never shipped in an FMU.
#
# usage: scripts/wine-run.sh PROGRAM.exe [ARGS...]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
target="${CARGO_TARGET_DIR:-$root/target}"
wine_dir="$target/wine"
shim="$wine_dir/shim/bcryptprimitives.dll"
source_c="$root/hosts/tests/c/bcryptprimitives.c"
mkdir -p "$wine_dir/shim"
export WINEPREFIX="$wine_dir/prefix"
export WINEDEBUG="${WINEDEBUG:--all}"
# no Mono or Gecko (they would be downloaded; nothing here needs them)
export WINEDLLOVERRIDES="mscoree,mshtml="
# parallel tests: one of them builds the shim and the prefix, the others wait
exec 9>"$wine_dir/lock"
flock 9
if [ ! -f "$shim" ] || [ "$source_c" -nt "$shim" ]; then
    x86_64-w64-mingw32-gcc -O2 -shared -Wall -Wextra -Werror -o "$shim" "$source_c" -lbcrypt
fi
if [ ! -f "$WINEPREFIX/system.reg" ]; then
    echo "wine-run: creating the wine prefix $WINEPREFIX" >&2
    wineboot --init >/dev/null 2>&1
    wineserver --wait
fi
flock --unlock 9
exec 9>&-
# Z: is the Unix root in every wine prefix
shim_dir="$(dirname "$shim")"
export WINEPATH="Z:${shim_dir//\//\\}${WINEPATH:+;$WINEPATH}"
exec wine "$@"
