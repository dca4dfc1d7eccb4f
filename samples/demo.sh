#!/usr/bin/env bash
# `make demo`: set up and build, make the volumes of the paper's Figure 2 (the nut, the bolt and
# the polygon, by voxel CSG), ray trace the scene, and say how long each step took and where the
# image is.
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
    awk -v name="$name" -v t0="$start" -v t1="$EPOCHREALTIME" 'BEGIN { printf "  %-40s %7.2f s\n", name, t1 - t0 }'
}

echo "Volt demo"
step "set-up and build (volt only)" make -s build-volt BUILD="$build"
mkdir -p "$out"
for part in nut bolt polygon; do
    step "volume samples/$part.vdb (volt csg)" "$volt" csg "samples/$part.csg" -o "samples/$part.vdb"
done
step "render samples/figure2/scene.toml" "$volt" render samples/figure2/scene.toml -o "$out/figure2.png"
echo "  (the paper's machine took 258 s for this image)"
echo "image: $(realpath "$out/figure2.png")"
echo "next: move through it in the browser with  $volt serve samples/figure2/scene.toml"
