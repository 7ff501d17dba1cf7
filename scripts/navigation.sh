#!/usr/bin/env bash
# Counts arrivals, collisions and the rest per world family for one controller over
# generated worlds: WORLDS worlds (default 20) of each family from seed SEED (default
# 1000), with sensor noise 0.01 m and dropout 0.02 when NOISY=1.
#
#   scripts/navigation.sh --supervisor rules/supervisor.fz
#   SEED=40000 NOISY=1 scripts/navigation.sh --q Q.json
#   scripts/navigation.sh --pilot bug2
set -euo pipefail
cd "$(dirname "$0")/.."
fzc=${FZC:-target/release/fzc}
[ -x "$fzc" ] || cargo build --release --quiet
seed=${SEED:-1000}
worlds=${WORLDS:-20}
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
families="random_field:10 random_field:20 random_field:30 baffles corridor u_trap rooms maze"
total_a=0 total_c=0 total_n=0
printf '%-16s %8s %9s %6s\n' family arrived collided other
for f in $families; do
    family=${f%%:*}
    label=$family
    [ "$family" != "$f" ] && label=${family}_${f#*:}
    {
        echo "version = 1"
        echo "max_steps = 3000"
        if [ "${NOISY:-0}" = 1 ]; then
            printf '[robot]\nnoise = 0.01\ndropout = 0.02\n'
        fi
        printf '[generate]\nfamily = "%s"\nseed = %s\ncount = %s\n' "$family" "$seed" "$worlds"
        if [ "$family" != "$f" ]; then
            echo "obstacles = ${f#*:}"
        fi
    } >"$dir/$label.toml"
    "$fzc" sim "$dir/$label.toml" "$@" --out "$dir/out" >"$dir/$label.txt"
    a=$(grep -c ': arrived' "$dir/$label.txt" || true)
    c=$(grep -c ': collided' "$dir/$label.txt" || true)
    n=$(wc -l <"$dir/$label.txt")
    printf '%-16s %8s %9s %6s\n' "$label" "$a" "$c" "$((n - a - c))"
    total_a=$((total_a + a)) total_c=$((total_c + c)) total_n=$((total_n + n))
done
printf '%-16s %8s %9s %6s   (of %s)\n' all "$total_a" "$total_c" "$((total_n - total_a - total_c))" "$total_n"
