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

# one FLL DATA [FZC_FILE] [fzc bench options]: fuzzylite on FLL, fzc on FZC_FILE (FLL
# when not given), both on DATA.
one() {
    local fll=$1 data=$2 mine=$1
    shift 2
    if [ $# -gt 0 ] && [ "${1#--}" = "$1" ]; then
        mine=$1
        shift
    fi
    local theirs ours
    theirs=$("$work/fuzzylite_bench" "$fll" "$data" | tail -1 | awk '{print $NF}')
    ours=$("$fzc" bench "$mine" --data "$data" "$@" | tail -1 | awk '{print $NF}')
    printf '%-30s fuzzylite %10.1f ns   fzc %8.1f ns   ratio %6.1fx   %s\n' \
        "$(basename "$fll") / $(basename "$mine")" "$theirs" "$ours" "$(echo "$theirs / $ours" | bc -l)" "$*"
}

if [ $# -ge 2 ]; then
    one "$@"
    exit 0
fi
# The standard set: rules/goal.fll (Centroid 100), and generated complete tables.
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
# fzc's own default: rules/goal.fz with exact centroids, against fuzzylite's Centroid 100.
one rules/goal.fll "$work/goal.fld" rules/goal.fz
for k in 2 3 4 5; do
    cargo run --release --quiet --example table_fll -- "$k" > "$work/table$k.fll"
    one "$work/table$k.fll" "$work/table$k.fld"
done
