#!/usr/bin/env bash
# How rendering cost grows, whole commands in one run: `volt render` against OpenVDB's
# `vdb_render -shader diffuse` on the same level set (bench/level-set-scene.sh: libcgal-demo's
# armadillo by `vdb_tool -mesh2ls dim=N`) with the same camera, one ray a pixel, diffuse shading,
# no shadows. For each volume size and image size: the best of 3 wall times, the peak memory of
# the 3, and the ratios volt / vdb_render.
# Usage: bench/render-scaling.sh [BUILD_DIR]; SIZES="256 512 1024 2048" IMAGES="16 1500" to change.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
read -r -a sizes <<< "${SIZES:-256 512 1024}"
read -r -a images <<< "${IMAGES:-16 1500}"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
source bench/level-set-scene.sh
level_set_mesh "$work" "$build"

source bench/best-time.sh

printf '| %s level set | image | volt (s) | vdb_render (s) | time ratio | volt (MiB) | vdb_render (MiB) | memory ratio |\n' "$mesh"
printf '|---|---|---|---|---|---|---|---|\n'
for n in "${sizes[@]}"; do
    level_set "$work" "$n"
    for px in "${images[@]}"; do
        level_set_scene "$work" "$px"
        read -r vt vm < <(best_time_and_peak 3 "$build/bin/volt" render "$work/scene.toml" -o "$work/volt.png")
        read -r ot om < <(best_time_and_peak 3 vdb_render "$work/ls.vdb" "$work/vdb_render.png" -res "${px}x${px}" -translate "$eye" \
            -lookat "$look" -up 0,1,0 -fov 40 -shader diffuse -samples 1)
        awk -v n="$n" -v px="$px" -v vt="$vt" -v vm="$vm" -v ot="$ot" -v om="$om" 'BEGIN {
            printf "| %d | %dx%d | %.3f | %.3f | %.2f | %.0f | %.0f | %.2f |\n", n, px, px, vt, ot, vt / ot, vm / 1024, om / 1024, vm / om
        }'
    done
done
