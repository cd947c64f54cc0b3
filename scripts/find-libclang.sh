#!/usr/bin/env bash
# Prints the libclang that bindgen would load to build the `fmi` crate's bindings
# (fmi-sys), and exits 0 if it is one; exits 1 if there is none (installing libclang1-14
# helps), 2 if LIBCLANG_PATH points where there is none (installing does not help:
# bindgen then searches only there), 3 without nm (binutils).
#
# The search is clang-sys 1.9.1's at run time (build/common.rs, build/dynamic.rs), which
# bindgen uses: if LIBCLANG_PATH is set, only that file or directory; otherwise the
# bin, lib and lib64 directories of `llvm-config --prefix` (LLVM_CONFIG_PATH names
# llvm-config), LD_LIBRARY_PATH, LIBRARY_PATH and the directory globs /usr/local/llvm*/lib*,
# /usr/local/lib*/*/*, /usr/local/lib*/*, /usr/local/lib*, /usr/lib*/*/*, /usr/lib*/*,
# /usr/lib*. In each directory the files libclang.so, libclang-*.so, libclang.so.*,
# libclang-*.so.*, except names containing "-cpp." (libclang-cpp is the C++ library,
# not libclang); of those, the 64-bit ELF files; of those, the highest version in
# clang-sys's reading of the file name, the first found on a tie. That file must also
# export clang_createIndex (`nm -D`), or it is not libclang.
#
# usage: scripts/find-libclang.sh [--root DIR]
#   --root DIR  look for the directory globs under DIR instead of / (for tests; the
#               environment variables are used as they are)
set -euo pipefail
shopt -s nullglob dotglob
export LC_ALL=C

root=""
if [ "${1:-}" = "--root" ]; then
    root="${2:?--root needs a directory}"
    shift 2
fi
if [ $# -ne 0 ]; then
    echo "usage: $0 [--root DIR]" >&2
    exit 64
fi

patterns=(libclang.so 'libclang-*.so' 'libclang.so.*' 'libclang-*.so.*')
candidates=()

# Splits $2 at every $1 into the array `parts`, keeping empty parts (like Rust's split).
split() {
    local rest=$2
    parts=()
    while :; do
        parts+=("${rest%%"$1"*}")
        [[ $rest == *"$1"* ]] || break
        rest=${rest#*"$1"}
    done
}

# The matching files of one directory, in clang-sys's order; "" is the current one.
search_directory() {
    local dir=${1:-.} pattern path
    for pattern in "${patterns[@]}"; do
        for path in "$dir"/$pattern; do
            # (a pattern without wildcards, libclang.so, stays as it is when missing)
            [ -e "$path" ] || [ -L "$path" ] || continue
            case "${path##*/}" in
            *-cpp.*) ;;
            *) candidates+=("$path") ;;
            esac
        done
    done
}

# The version clang-sys reads from a file name: the dot-separated parts after
# "libclang.so.", or between "libclang-" and the last three characters (".so");
# a part that is not a u32 counts as 0. libclang.so has the empty version, the lowest.
version_of() {
    local name=$1 part out=()
    if [[ $name == libclang.so.* ]]; then
        split . "${name#libclang.so.}"
    elif [[ $name == libclang-* ]]; then
        split . "${name:9:${#name}-12}"
    else
        echo ""
        return
    fi
    for part in "${parts[@]}"; do
        if [[ $part =~ ^\+?[0-9]{1,18}$ ]] && ((10#${part#+} <= 4294967295)); then
            out+=($((10#${part#+})))
        else
            out+=(0)
        fi
    done
    echo "${out[*]}"
}

# True if version $1 is greater than $2 (space-separated, compared like Vec<u32>).
newer() {
    local -a a b
    read -r -a a <<<"$1"
    read -r -a b <<<"$2"
    local i
    for ((i = 0; i < ${#a[@]} && i < ${#b[@]}; i++)); do
        [ "${a[i]}" -gt "${b[i]}" ] && return 0
        [ "${a[i]}" -lt "${b[i]}" ] && return 1
    done
    [ ${#a[@]} -gt ${#b[@]} ]
}

if ! command -v nm >/dev/null 2>&1; then
    echo "nm (binutils) is needed to tell libclang from other files" >&2
    exit 3
fi

if [ -n "${LIBCLANG_PATH+set}" ]; then
    where="LIBCLANG_PATH=$LIBCLANG_PATH"
    # a file of the patterns itself, else a directory holding them
    if [ -n "$LIBCLANG_PATH" ] && [ "$LIBCLANG_PATH" != / ]; then
        search_directory "$(dirname -- "$LIBCLANG_PATH")"
    fi
    file=""
    for c in "${candidates[@]}"; do
        if [ "${c##*/}" = "$(basename -- "$LIBCLANG_PATH")" ]; then
            file=$c
            break
        fi
    done
    if [ -n "$file" ]; then
        candidates=("$file")
    else
        candidates=()
        search_directory "$LIBCLANG_PATH"
    fi
else
    where="the directories bindgen searches"
    if prefix=$("${LLVM_CONFIG_PATH:-llvm-config}" --prefix 2>/dev/null); then
        prefix=${prefix%%$'\n'*}
        for sub in bin lib lib64; do
            search_directory "$prefix/$sub"
        done
    fi
    for variable in LD_LIBRARY_PATH LIBRARY_PATH; do
        if [ -n "${!variable+set}" ]; then
            split : "${!variable}"
            for dir in "${parts[@]}"; do
                search_directory "$dir"
            done
        fi
    done
    for glob in /usr/local/llvm*/lib* /usr/local/lib*/*/* /usr/local/lib*/* /usr/local/lib* \
        /usr/lib*/*/* /usr/lib*/* /usr/lib*; do
        shopt -s nocaseglob
        dirs=("$root"$glob)
        shopt -u nocaseglob
        for dir in "${dirs[@]}"; do
            [ -d "$dir" ] && search_directory "$dir"
        done
    done
fi

best="" best_version=""
for c in "${candidates[@]}"; do
    # 64-bit ELF: magic 7f 'E' 'L' 'F', class 2
    [ "$(head -c 5 -- "$c" 2>/dev/null | od -An -tx1 | tr -d ' \n')" = 7f454c4602 ] || continue
    version=$(version_of "${c##*/}")
    if [ -z "$best" ] || newer "$version" "$best_version"; then
        best=$c best_version=$version
    fi
done

status=1
[ -n "${LIBCLANG_PATH+set}" ] && status=2
if [ -z "$best" ]; then
    echo "no libclang in $where (libclang.so, libclang-*.so, libclang.so.*, libclang-*.so.*, not *-cpp.*, 64-bit ELF)" >&2
    exit $status
fi
if ! nm -D --defined-only -- "$best" 2>/dev/null |
    awk '$3 == "clang_createIndex" || index($3, "clang_createIndex@") == 1 { found = 1 } END { exit !found }'; then
    echo "$best, which bindgen would load from $where, does not export clang_createIndex: not libclang" >&2
    exit $status
fi
echo "$best"
