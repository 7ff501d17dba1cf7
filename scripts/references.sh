#!/usr/bin/env bash
# Recomputes the reference tables of tests/data/conformance with Debian's fuzzylite 6.0:
# for each ENGINE.fll, ENGINE.ref.fld is fuzzylite's output on ENGINE.in.fld (inputs,
# then outputs, 17 decimals). Needs `apt-get install fuzzylite`.
#
#   scripts/references.sh            # recompute every table
#   scripts/references.sh --new 7 8  # first add random engines of seeds 7 and 8
set -euo pipefail
cd "$(dirname "$0")/.."
dir=tests/data/conformance
if [ "${1:-}" = "--new" ]; then
    shift
    cargo run --quiet --example random_fll -- "$dir" "$@"
fi
command -v fuzzylite >/dev/null || { echo "fuzzylite is not installed: apt-get install fuzzylite" >&2; exit 2; }
for fll in "$dir"/*.fll; do
    stem=${fll%.fll}
    out=$(fuzzylite -i "$fll" -of fld -d "$stem.in.fld" -decimals 17 -dheader false)
    # fuzzylite exits 0 on errors and prints them among the data.
    if grep -qi error <<<"$out"; then
        echo "fuzzylite failed on $fll:" >&2
        echo "$out" | head -5 >&2
        exit 1
    fi
    printf '%s\n' "$out" > "$stem.ref.fld"
    echo "$stem.ref.fld: $(wc -l < "$stem.ref.fld") rows"
done
