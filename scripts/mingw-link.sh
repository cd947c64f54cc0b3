#!/bin/sh
# The linker of the x86_64-windows build (fmu-build passes it as -Clinker): MinGW-w64's
# gcc, run in the output's directory with the inputs from that directory spelled
# relative to it.
#
# Why: GNU ld orders a DLL's import directory (the .idata$2 entries) by the path of each
# input file as spelled on its command line. The std's raw-dylib imports
# (bcryptprimitives.dll, api-ms-win-core-synch) come inside libstd's rlib, which rustc
# spells with its absolute path in the target directory, while MinGW's import libraries
# lie under /usr. A checkout under /tmp therefore put those imports before kernel32's
# and one under /work after them: the same sources gave two different DLLs. Spelled
# "./libstd-....rlib", every input of the target directory sorts the same way wherever
# the checkout is, and the DLL's bytes no longer depend on its path.
set -eu
out=
prev=
for arg in "$@"; do
    if [ "$prev" = "-o" ]; then
        out=$arg
    fi
    prev=$arg
done
if [ -n "$out" ]; then
    dir=$(dirname -- "$out")
    n=$#
    while [ "$n" -gt 0 ]; do
        arg=$1
        shift
        case $arg in
        "$dir"/*) arg="./${arg#"$dir"/}" ;;
        esac
        set -- "$@" "$arg"
        n=$((n - 1))
    done
    cd -- "$dir"
fi
exec x86_64-w64-mingw32-gcc "$@"
