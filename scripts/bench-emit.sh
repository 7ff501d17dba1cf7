#!/usr/bin/env bash
# Times fuzzylite 6.0, `fzc bench` (the evaluator), and the C (cc -O2) and Rust (rustc -O)
# that `fzc emit` writes, on the same engines and inputs, in one run, and prints the
# ratios. Needs Debian's libfuzzylite-dev and g++ for the fuzzylite column.
#
#   scripts/bench-emit.sh ENGINE.fll DATA.fld [ENGINE]   # fuzzylite on the FLL file,
#                                                        # the rest on ENGINE (default: it)
#   scripts/bench-emit.sh            # the standard set: goal reaching, 625 rules
set -euo pipefail
cd "$(dirname "$0")/.."
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cargo build --release --quiet
fzc=target/release/fzc
g++ -O2 -std=c++11 -o "$work/fuzzylite_bench" scripts/fuzzylite_bench.cpp -lfuzzylite

one() {
    local fll=$1 data=$2 engine=${3:-$1}
    rm -rf "$work/c" "$work/rs"
    "$fzc" emit "$engine" --to c -o "$work/c" --prefix engine
    cc -std=c99 -O2 -Wall -Wextra -Werror -pedantic -c "$work/c/engine.c" -o "$work/engine.o"
    cc -O2 -I"$work/c" scripts/emit_bench.c "$work/engine.o" -o "$work/emit_bench" -lm
    "$fzc" emit "$engine" --to rust -o "$work/rs" --prefix engine
    cp scripts/emit_bench.rs "$work/rs/main.rs"
    rustc --edition 2021 -O -o "$work/emit_bench_rs" "$work/rs/main.rs"
    local theirs ours c rust
    # The four alternate, each once, so that a change of the machine's load falls on all.
    theirs=$("$work/fuzzylite_bench" "$fll" "$data" | tail -1 | awk '{print $NF}')
    ours=$("$fzc" bench "$engine" --data "$data" | tail -1 | awk '{print $NF}')
    c=$("$work/emit_bench" "$data" | tail -1 | awk '{print $NF}')
    rust=$("$work/emit_bench_rs" "$data" | tail -1 | awk '{print $NF}')
    printf '%-26s fuzzylite %9.1f ns  fzc bench %7.1f ns  C %7.1f ns  Rust %7.1f ns   fuzzylite/C %6.1fx  fzc/C %5.2fx  fzc/Rust %5.2fx\n' \
        "$(basename "$engine")" "$theirs" "$ours" "$c" "$rust" \
        "$(echo "$theirs / $c" | bc -l)" "$(echo "$ours / $c" | bc -l)" "$(echo "$ours / $rust" | bc -l)"
}

if [ $# -ge 2 ]; then
    one "$@"
    exit 0
fi
python3 - "$work" <<'PY'
import random, sys
work = sys.argv[1]
random.seed(7)
with open(f"{work}/goal.fld", "w") as f:
    for _ in range(1000):
        f.write(f"{random.uniform(0, 5)} {random.uniform(-180, 180)}\n")
with open(f"{work}/table4.fld", "w") as f:
    for _ in range(1000):
        f.write(" ".join(str(random.random()) for _ in range(4)) + "\n")
PY
one rules/goal.fll "$work/goal.fld"
# fzc's own default: rules/goal.fz with exact centroids, against fuzzylite's Centroid 100.
one rules/goal.fll "$work/goal.fld" rules/goal.fz
cargo run --release --quiet --example table_fll -- 4 > "$work/table4.fll"
one "$work/table4.fll" "$work/table4.fld"
