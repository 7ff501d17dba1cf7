#!/usr/bin/env bash
# Times fuzzylite 6.0 and fzc on the same engine and inputs, in one run, and prints the
# ratio. Needs Debian's libfuzzylite-dev and g++ (apt-get install libfuzzylite-dev g++).
#
#   scripts/bench-fuzzylite.sh ENGINE.fll DATA.fld [fzc bench options...]
#   scripts/bench-fuzzylite.sh            # the standard set: goal reaching, 625 rules
set -euo pipefail
cd "$(dirname "$0")/.."
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
g++ -O2 -std=c++11 -o "$work/fuzzylite_bench" scripts/fuzzylite_bench.cpp -lfuzzylite
cargo build --release --quiet
fzc=target/release/fzc

one() {
    local fll=$1 data=$2
    shift 2
    local theirs ours
    theirs=$("$work/fuzzylite_bench" "$fll" "$data" | tail -1 | awk '{print $NF}')
    ours=$("$fzc" bench "$fll" --data "$data" "$@" | tail -1 | awk '{print $NF}')
    printf '%-34s fuzzylite %10.1f ns   fzc %8.1f ns   ratio %6.1fx   %s\n' \
        "$(basename "$fll")" "$theirs" "$ours" "$(echo "$theirs / $ours" | bc -l)" "$*"
}

if [ $# -ge 2 ]; then
    one "$@"
    exit 0
fi
# The standard set: rules/goal.fll (Centroid 100), and generated complete tables.
"$fzc" eval rules/goal.fz --data /dev/null >/dev/null 2>&1 || true
python3 - "$work" <<'PY'
import random, sys
work = sys.argv[1]
random.seed(7)
with open(f"{work}/goal.fld", "w") as f:
    for _ in range(1000):
        f.write(f"{random.uniform(0, 5)} {random.uniform(-180, 180)}\n")
for k in (2, 3, 4, 5):
    with open(f"{work}/table{k}.fld", "w") as f:
        for _ in range(1000):
            f.write(" ".join(str(random.random()) for _ in range(k)) + "\n")
PY
one rules/goal.fll "$work/goal.fld"
one rules/goal.fll "$work/goal.fld" --profile exact
for k in 2 3 4 5; do
    cargo run --release --quiet --example table_fll -- "$k" > "$work/table$k.fll"
    one "$work/table$k.fll" "$work/table$k.fld"
done
