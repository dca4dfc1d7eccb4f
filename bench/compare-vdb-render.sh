#!/usr/bin/env bash
# Whole-command comparison, in one run: `volt render` against OpenVDB's `vdb_render` on the
# same level set (the torus knot of bench/BenchMesh.cpp made a level set by vdb_tool at dim
# 256), the same camera and resolution (512x512, one ray a pixel), diffuse shading only, no
# shadows. Prints the best of 3 wall times and their ratio. Usage: bench/compare-vdb-render.sh [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$build/bin/volt_bench_mesh" "$work/knot.obj" > /dev/null
vdb_tool -read "$work/knot.obj" -mesh2ls dim=256 -write "$work/knot_ls.vdb" > /dev/null
cat > "$work/knot.toml" <<'TOML'
[image]
width = 512
height = 512
[camera]
eye = [0, 30, -110]
look_at = [3, 0, 0]
fov = 40
[render]
max_depth = 0
ambient = 0
[[light]]
type = "directional"
direction = [0.027, -0.263, 0.964]  # along the view axis, as vdb_render's headlight
[[object]]
volume = "knot_ls.vdb"
receive_shadows = false
material = { color = [1, 1, 1], diffuse = 1 }
TOML

source bench/best-time.sh

vt=$(best_time 3 "$build/bin/volt" render "$work/knot.toml" -o "$work/volt.png")
ot=$(best_time 3 vdb_render "$work/knot_ls.vdb" "$work/vdb_render.png" -res 512x512 -translate 0,30,-110 -lookat 3,0,0 \
    -up 0,1,0 -fov 40 -shader diffuse -samples 1)
awk -v vt="$vt" -v ot="$ot" 'BEGIN {
    printf "| command | time (s) |\n|---|---|\n"
    printf "| volt render, 512x512, 1 ray a pixel | %.2f |\n", vt
    printf "| vdb_render -shader diffuse -res 512x512 | %.2f |\n", ot
    printf "| ratio volt / vdb_render | %.2f |\n", vt / ot
}'
