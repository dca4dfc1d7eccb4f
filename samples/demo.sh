#!/usr/bin/env bash
# `make demo`: set up and build, make the sample scene's volumes, render it, and say how long
# each step took and where the image is.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
volt="$build/bin/volt"
out="$build/demo"

step() {
    local name=$1
    shift
    local start=$EPOCHREALTIME
    "$@"
    awk -v name="$name" -v t0="$start" -v t1="$EPOCHREALTIME" 'BEGIN { printf "  %-34s %7.2f s\n", name, t1 - t0 }'
}

echo "Volt demo"
step "set-up and build" make -s build BUILD="$build"
mkdir -p "$out"
step "volume samples/sphere/sphere.vdb" "$volt" csg 'sphere(radius=20)' --voxel-size 1 -o samples/sphere/sphere.vdb
step "render samples/sphere/scene.toml" "$volt" render samples/sphere/scene.toml -o "$out/sphere.png"
for part in nut bolt polygon; do
    step "volume samples/$part.vdb" "$volt" csg "samples/$part.csg" -o "samples/$part.vdb"
done
step "render samples/figure2/parts.toml" "$volt" render samples/figure2/parts.toml -o "$out/figure2-parts.png"
echo "images: $(realpath "$out/sphere.png")"
echo "        $(realpath "$out/figure2-parts.png")"
