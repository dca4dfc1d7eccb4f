#!/usr/bin/env bash
# How rendering cost grows, whole commands in one run: `volt render` against OpenVDB's
# `vdb_render -shader diffuse` on the same level set - libcgal-demo's armadillo (52,000
# triangles; the torus knot of bench/BenchMesh.cpp where that package is not installed) made a
# level set by `vdb_tool -mesh2ls dim=N` - with the same camera, one ray a pixel, diffuse shading,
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
cgal=/usr/share/doc/libcgal-dev/data.tar.gz
if [ -f "$cgal" ]; then
    tar -xzf "$cgal" -C "$work" data/meshes/armadillo.off
    assimp export "$work/data/meshes/armadillo.off" "$work/mesh.obj" > /dev/null
    mesh=armadillo eye="0,21.5,-330" look="0,21.5,0"
else
    "$build/bin/volt_bench_mesh" "$work/mesh.obj" > /dev/null
    mesh=knot eye="0,30,-110" look="3,0,0"
fi

source bench/best-time.sh

printf '| %s level set | image | volt (s) | vdb_render (s) | time ratio | volt (MiB) | vdb_render (MiB) | memory ratio |\n' "$mesh"
printf '|---|---|---|---|---|---|---|---|\n'
for n in "${sizes[@]}"; do
    vdb_tool -read "$work/mesh.obj" -mesh2ls dim="$n" -write "$work/ls.vdb" > /dev/null 2>&1
    for px in "${images[@]}"; do
        cat > "$work/scene.toml" <<TOML
[image]
width = $px
height = $px
[camera]
eye = [$eye]
look_at = [$look]
fov = 40
[render]
max_depth = 0
ambient = 0
[[light]]
type = "directional"
direction = [0, 0, 1]  # along the view axis, as vdb_render's headlight
[[object]]
volume = "ls.vdb"
receive_shadows = false
material = { color = [1, 1, 1], diffuse = 1 }
TOML
        read -r vt vm < <(best_time_and_peak 3 "$build/bin/volt" render "$work/scene.toml" -o "$work/volt.png")
        read -r ot om < <(best_time_and_peak 3 vdb_render "$work/ls.vdb" "$work/vdb_render.png" -res "${px}x${px}" -translate "$eye" \
            -lookat "$look" -up 0,1,0 -fov 40 -shader diffuse -samples 1)
        awk -v n="$n" -v px="$px" -v vt="$vt" -v vm="$vm" -v ot="$ot" -v om="$om" 'BEGIN {
            printf "| %d | %dx%d | %.3f | %.3f | %.2f | %.0f | %.0f | %.2f |\n", n, px, px, vt, ot, vt / ot, vm / 1024, om / 1024, vm / om
        }'
    done
done
