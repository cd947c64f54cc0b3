#!/usr/bin/env bash
# Instructions per step of the stepping scenarios of benches/step_profile.rs, counted by
# callgrind (deterministic, unlike wall-clock times on a shared machine), and optionally
# the minimum time per step over many short bursts.
#
#   scripts/step_counts.sh                 # every scenario, this checkout's build
#   RAILRIDE_LIB=/path/librailride.so scripts/step_counts.sh abi-step abi-ride
#                                          # the abi-* scenarios on another build
#   TIME=1 scripts/step_counts.sh          # also the minimum wall-clock time per step
#
# Valgrind does not emulate AVX-512: under callgrind the library's kernel runs its AVX2
# path (the kernel-avx512f-* scenarios are skipped there); the times use the CPU's own.
set -euo pipefail
cd "$(dirname "$0")/.."
cargo bench --bench step_profile --no-run --quiet 2>/dev/null
bin=$(ls -t target/release/deps/step_profile-* | grep -v '\.d$' | head -1)
steps=2000
scenarios=("$@")
if [ ${#scenarios[@]} -eq 0 ]; then
    scenarios=(abi-step abi-set-step abi-ride abi-dostep abi-get26 abi-get1 abi-get0 abi-set4
        me-axles me-harmonic me-random lib-step lib-ride kernel-sse2-held kernel-avx2-held kernel-avx512f-held
        kernel-sse2-ramp kernel-avx2-ramp kernel-avx512f-ramp)
fi
out=$(mktemp -d)
printf '%-22s %14s %s\n' scenario "instr/step" "${TIME:+time}"
for s in "${scenarios[@]}"; do
    count="-"
    if [[ $s != kernel-avx512f-* ]]; then
        valgrind --tool=callgrind --callgrind-out-file="$out/$s.out" \
            --toggle-collect='*measured_*' "$bin" "$s" "$steps" >/dev/null 2>"$out/$s.log"
        count=$(awk '/Collected/ {printf "%.0f", $4 / '"$steps"'}' "$out/$s.log")
    fi
    time=""
    if [ -n "${TIME:-}" ]; then
        time=$(RAILRIDE_TIME=2000 "$bin" "$s" 500)
    fi
    printf '%-22s %14s %s\n' "$s" "$count" "$time"
done
rm -rf "$out"
