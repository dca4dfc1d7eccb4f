#!/usr/bin/env bash
# The paper's Figure 11 flight (samples/figure11: 60 frames at 450x450, the silicon charge density
# as an isosurface, a reflective polygon, two lights with shadows, one sample a pixel), in one run:
# - volt: `volt render flight.toml -o f-%04d.png`, one process for every frame;
# - volt, 60 commands: `volt render flight.toml --frames F` for each F, as a script would;
# - POV-Ray 3.7: the same animation, `+KFI0 +KFF59`, frame_number driving the camera along the
#   same path (bench/CameraPath.cpp prints Volt's camera of each frame), the density as a 16-bit
#   df3 isosurface at the same isovalue (`interpolate 1`, trilinear as Volt's; bench/Df3Export.cpp).
# Prints the wall times, best of ROUNDS (default 2) taken in turn, and the ratios, and where the
# frames are. Needs samples/figure11/render.sh run first (it makes silicon.vdb).
# Usage: bench/compare-animation.sh [BUILD_DIR] [OUT_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
out=${2:-$build/bench-animation}
rounds=${ROUNDS:-2}
command -v povray > /dev/null || { echo "compare-animation: needs POV-Ray 3.7: apt-get install povray" >&2; exit 1; }
here=samples/figure11
[ -f $here/silicon.vdb ] || { echo "compare-animation: run $here/render.sh first" >&2; exit 1; }
mkdir -p "$out"/{volt,separate,povray}
frames=60

cat > "$out/flight.pov" <<POV
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 6 ambient_light rgb 1 }
background { rgb <0.02, 0.02, 0.06> }
$("$build/bin/volt_camera_path" $here/flight.toml)
camera { perspective location Eyes[frame_number] look_at Looks[frame_number] sky Ups[frame_number]
         right -x up y angle 50 }
light_source { <60, 80, -40> color rgb 0.9 }
light_source { <-40, 20, 60> color rgb <0.8, 0.85, 1.0> * 0.5 }
#declare Density = function { pattern { density_file df3 "silicon.df3" interpolate 1 } }
isosurface {
    function { 0.06 - Density(x, y, z) }
    contained_by { box { 0, 1 } }
    threshold 0
    accuracy 0.0002
    $("$build/bin/volt_df3" $here/silicon.vdb "$out/silicon.df3")
    pigment { rgb <0.95, 0.75, 0.3> }
    finish { ambient 0.084 diffuse 0.7 phong 0.5 phong_size 40 }
}
polygon { 4, <-12, -2, -12>, <22, -2, -12>, <22, -2, 42>, <-12, -2, 42>
          pigment { rgb <0.3, 0.4, 0.6> } finish { ambient 0.084 diffuse 0.7 reflection 0.3 } }
POV

source bench/best-time.sh
volt=$(realpath "$build/bin/volt")
separate() {
    for ((f = 0; f < frames; ++f)); do
        "$volt" render $here/flight.toml --frames $f -o "$out/separate/f-$(printf %04d $f).png"
    done
}
vt="" st="" pt=""
for ((round = 1; round <= rounds; ++round)); do
    v=$(best_time 1 "$volt" render $here/flight.toml -o "$out/volt/f-%04d.png")
    s=$(best_time 1 separate)
    p=$(cd "$out" && best_time 1 povray +Iflight.pov +Opovray/f.png +W450 +H450 +KFI0 +KFF$((frames - 1)) -A -D +FN)
    vt=$(awk -v a="$v" -v b="$vt" 'BEGIN { print (b == "" || a < b) ? a : b }')
    st=$(awk -v a="$s" -v b="$st" 'BEGIN { print (b == "" || a < b) ? a : b }')
    pt=$(awk -v a="$p" -v b="$pt" 'BEGIN { print (b == "" || a < b) ? a : b }')
done
printf '| run | wall time (s) | a frame (s) | ratio to volt |\n|---|---|---|---|\n'
awk -v v="$vt" -v s="$st" -v p="$pt" -v n="$frames" 'BEGIN {
    printf "| volt render, one process | %.2f | %.3f | 1 |\n", v, v / n
    printf "| volt render, %d commands | %.2f | %.3f | %.2f |\n", n, s, s / n, s / v
    printf "| povray +KFI0 +KFF%d | %.1f | %.2f | %.1f |\n", n - 1, p, p / n, p / v }'
echo "frames: $out/{volt,separate,povray}/"
