#!/usr/bin/env bash
# Whole-command comparison, in one run: `volt voxelize` against OpenVDB's
# `vdb_tool -read mesh.obj -mesh2ls dim=256` on the same mesh at the same voxel size (both with a
# band of 3 voxels each side). Prints the best of 3 wall times and the peak memory of each, and
# their ratios. Usage: bench/compare-vdb-tool.sh [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$build/bin/volt_bench_mesh" "$work/knot.obj"

measure() {  # prints "best_seconds peak_kib" over 3 runs
    local best="" peak=0
    for _ in 1 2 3; do
        /usr/bin/time -f "%e %M" -o "$work/time" "$@" > /dev/null 2>&1
        read -r t m < "$work/time"
        if [ -z "$best" ] || awk -v a="$t" -v b="$best" 'BEGIN { exit !(a < b) }'; then best=$t; fi
        [ "$m" -gt "$peak" ] && peak=$m
    done
    echo "$best $peak"
}

read -r vt vm < <(measure "$build/bin/volt" voxelize "$work/knot.obj" --resolution 256 -o "$work/volt.vdb")
read -r ot om < <(measure vdb_tool -read "$work/knot.obj" -mesh2ls dim=256 -write "$work/vdb_tool.vdb")
vdb_print -l "$work/volt.vdb" | grep -E "Dimensions|active voxels" | sed 's/^/  volt:     /'
vdb_print -l "$work/vdb_tool.vdb" | grep -E "Dimensions|active voxels" | sed 's/^/  vdb_tool: /'
awk -v vt="$vt" -v vm="$vm" -v ot="$ot" -v om="$om" 'BEGIN {
    printf "| command | time (s) | peak memory (MiB) |\n|---|---|---|\n"
    printf "| volt voxelize --resolution 256 | %.2f | %.0f |\n", vt, vm / 1024
    printf "| vdb_tool -mesh2ls dim=256 | %.2f | %.0f |\n", ot, om / 1024
    printf "| ratio volt / vdb_tool | %.2f | %.2f |\n", vt / ot, vm / om
}'
