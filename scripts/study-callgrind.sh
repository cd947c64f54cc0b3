#!/usr/bin/env bash
# Instruction counts of `railride study` on its defaults, stage by stage and as a whole
# process, under callgrind (deterministic, unlike wall time on a shared machine).
#
#   scripts/study-callgrind.sh            # this checkout
#
# Stages: benches/study_stages.rs run once per stage (`--once`), with a callgrind dump
# before each stage function; the cost between two dumps belongs to the stage named by
# the first. Needs valgrind and python3.
set -euo pipefail
cd "$(dirname "$0")/.."
cargo build --release --bin railride
bench=$(cargo bench --bench study_stages --no-run --message-format=json 2>/dev/null |
    python3 -c 'import json,sys
for l in sys.stdin:
    m = json.loads(l)
    if m.get("reason") == "compiler-artifact" and m.get("executable") and m["target"]["name"] == "study_stages":
        print(m["executable"])')
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
valgrind --tool=callgrind --dump-before='*stage_*' --callgrind-out-file="$scratch/stages" \
    "$bench" --once >/dev/null 2>"$scratch/stages.log"
valgrind --tool=callgrind --callgrind-out-file="$scratch/process" \
    target/release/railride study --out "$scratch/results" >/dev/null 2>"$scratch/process.log"
python3 - "$scratch" <<'PY'
import glob, re, sys
scratch = sys.argv[1]
files = sorted(
    (f for f in glob.glob(f"{scratch}/stages.*") if f.rsplit(".", 1)[1].isdigit()),
    key=lambda f: int(f.rsplit(".", 1)[1]),
)
files.append(f"{scratch}/stages")  # the final dump, at exit
cost, order, current = {}, [], "(before the first stage)"
for f in files:
    text = open(f).read()
    summary = re.search(r"^summary: (\d+)", text, re.M)
    if current not in cost:
        order.append(current)
        cost[current] = 0
    cost[current] += int(summary.group(1)) if summary else 0
    trigger = re.search(r"--dump-before=\S*::(stage_\w+)$", re.search(r"desc: Trigger: (.*)", text).group(1))
    if trigger:
        current = trigger.group(1)
print(f"{'stage':<36} {'instructions':>14}")
for s in order:
    print(f"{s:<36} {cost[s] / 1e6:12.1f} M")
total = re.search(r"refs:\s+([\d,]+)", open(f"{scratch}/process.log").read()).group(1)
print(f"{'railride study, whole process':<36} {int(total.replace(',', '')) / 1e6:12.1f} M")
PY
