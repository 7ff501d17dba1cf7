#!/usr/bin/env bash
# Times the C that `fzc emit` writes (cc -O2) beside `fzc bench`, on the same engines and
# inputs, in one run, and prints the ratio.
#
#   scripts/bench-emit.sh ENGINE DATA.fld
#   scripts/bench-emit.sh            # the standard set: goal reaching, 625 rules
set -euo pipefail
cd "$(dirname "$0")/.."
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cargo build --release --quiet
fzc=target/release/fzc

one() {
    local engine=$1 data=$2
    "$fzc" emit "$engine" --to c -o "$work/c" --prefix engine
    cc -std=c99 -O2 -Wall -Wextra -Werror -pedantic -c "$work/c/engine.c" -o "$work/engine.o"
    cc -O2 -I"$work/c" scripts/emit_bench.c "$work/engine.o" -o "$work/emit_bench" -lm
    local emitted ours
    emitted=$("$work/emit_bench" "$data" | tail -1 | awk '{print $NF}')
    ours=$("$fzc" bench "$engine" --data "$data" | tail -1 | awk '{print $NF}')
    printf '%-24s fzc bench %8.1f ns   emitted C %8.1f ns   ratio %5.2fx\n' \
        "$(basename "$engine")" "$ours" "$emitted" "$(echo "$ours / $emitted" | bc -l)"
}

if [ $# -ge 2 ]; then
    one "$1" "$2"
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
one rules/goal.fz "$work/goal.fld"
one rules/goal.fll "$work/goal.fld"
cargo run --release --quiet --example table_fll -- 4 > "$work/table4.fll"
one "$work/table4.fll" "$work/table4.fld"
