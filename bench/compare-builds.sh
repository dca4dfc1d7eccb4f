#!/usr/bin/env bash
# Two builds of volt on one render, alternated so that the machine's drift reaches both alike:
# N rounds of `A render SCENE`, then `B render SCENE`, each a whole command; prints each build's
# min and median wall time and the ratio B / A of the mins. How docs/performance.md measures a
# change against the build before it (copy build/bin/volt aside, rebuild, compare).
# Usage: bench/compare-builds.sh N SCENE.toml A B [volt render options...]
#   cp build/bin/volt /tmp/volt-before; ...; bench/compare-builds.sh 10 samples/figure2/scene.toml /tmp/volt-before build/bin/volt
set -euo pipefail
if [ $# -lt 4 ]; then
    sed -n '2,7p' "$0" | sed 's/^# \{0,1\}//'
    exit 2
fi
rounds=$1 scene=$2 a=$3 b=$4
shift 4
out=$(mktemp --suffix=.png)
times=$(mktemp)
trap 'rm -f "$out" "$times"' EXIT
for ((i = 0; i < rounds; ++i)); do
    for build in "$a" "$b"; do
        t0=$EPOCHREALTIME
        "$build" render "$scene" -o "$out" "$@" > /dev/null 2>&1
        awk -v w="$build" -v s="$t0" -v e="$EPOCHREALTIME" 'BEGIN { printf "%s %.6f\n", w, e - s }' >> "$times"
    done
done
summary() {  # min and median of one build's times
    grep -F -- "$1 " "$times" | awk '{ print $NF }' | sort -g |
        awk '{ t[NR] = $1 } END { m = NR % 2 ? t[(NR + 1) / 2] : (t[NR / 2] + t[NR / 2 + 1]) / 2; printf "%.4f %.4f", t[1], m }'
}
read -r amin amed <<< "$(summary "$a")"
read -r bmin bmed <<< "$(summary "$b")"
printf '| build | min (s) | median (s) |\n|---|---|---|\n| %s | %s | %s |\n| %s | %s | %s |\n' "$a" "$amin" "$amed" "$b" "$bmin" "$bmed"
awk -v a="$amin" -v b="$bmin" 'BEGIN { printf "ratio of the mins, B / A: %.3f\n", b / a }'
