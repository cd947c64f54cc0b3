#!/usr/bin/env bash
# Reproducibility: rebuilds every platform's library and both FMUs from a copy of the
# sources at another path, in a fresh target directory (nothing cached: the native
# dependencies, the win64 std and the aarch64 dependencies are all compiled again), and
# compares them byte for byte with what scripts/fmu-all-platforms.sh left in target/.
# Only the aarch64 std (Debian's prebuilt libstd-rust-web-dev:arm64, an input and not a
# build product) is shared.
#
# What makes the bytes independent of the path and the time: workspace sources reach
# rustc as relative paths; the cross builds remap the cargo home and the std sources
# (--remap-path-prefix); the PE header gets no link time (ld --no-insert-timestamp); the
# ELF build ids are hashes of the contents; the FMUs' zip entries carry a fixed date; and
# the build records name the cargo home and the sysroot instead of spelling them out; and
# the win64 link spells the target directory's inputs relative to the output
# (scripts/mingw-link.sh), because GNU ld orders a DLL's imports by the input paths.
set -euo pipefail
cd "$(dirname "$0")/.."
root="$PWD"
target="${CARGO_TARGET_DIR:-$root/target}"
if [ ! -f "$target/fmu/railride.fmu" ] || [ ! -d "$target/fmu/platforms/aarch64-linux" ]; then
    echo "error: run scripts/fmu-all-platforms.sh first" >&2
    exit 1
fi
# the copy lies on the other side of /usr (MinGW's import libraries) from the checkout
# in the byte order of paths, so that bytes depending on that order differ here
if [ "$(printf '%s\n' "$root" /usr | LC_ALL=C sort | head -1)" = /usr ]; then
    base=/tmp
else
    base=/var/tmp
fi
copy="$(mktemp -d "$base/railride-reproducible.XXXXXX")"
trap 'rm -rf "$copy"' EXIT
mkdir -p "$copy/railride"
# the working tree as it is (tracked and new files, without target/ and .venv/)
git ls-files -z --cached --others --exclude-standard | tar --null -T - -cf - | tar -xf - -C "$copy/railride"
echo "check-reproducible: building again in $copy/railride with target $copy/target"
start=$(date +%s)
(cd "$copy/railride" \
    && CARGO_TARGET_DIR="$copy/target" RAILRIDE_AARCH64_SYSROOT="$target/sysroot/aarch64/usr" \
        cargo run --release -p fmu-build -- --all-platforms >"$copy/build.log" 2>&1) \
    || { tail -40 "$copy/build.log"; exit 1; }
echo "check-reproducible: rebuilt in $(( $(date +%s) - start )) s"
# each platform's build from scratch, for BENCHMARKS.md
grep -E '^fmu-build: |Finished' "$copy/build.log" || true
status=0
for file in platforms/x86_64-linux/railride.so platforms/x86_64-windows/railride.dll \
    platforms/aarch64-linux/railride.so platforms/x86_64-linux/build-info.txt \
    platforms/x86_64-windows/build-info.txt platforms/aarch64-linux/build-info.txt \
    railride.fmu; do
    if cmp -s "$target/fmu/$file" "$copy/target/fmu/$file"; then
        echo "identical: $file ($(stat -c %s "$target/fmu/$file") bytes, sha256 $(sha256sum "$target/fmu/$file" | cut -c1-16)...)"
    else
        echo "DIFFERS:   $file" >&2
        cmp "$target/fmu/$file" "$copy/target/fmu/$file" >&2 || true
        status=1
    fi
done
if [ "$status" -ne 0 ]; then
    echo "check-reproducible: the rebuild differs" >&2
    exit 1
fi
echo "check-reproducible: every library and both FMUs are byte-identical"
