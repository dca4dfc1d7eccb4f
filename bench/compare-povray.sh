#!/usr/bin/env bash
# Whole-command comparison, in one run: `volt render` against POV-Ray 3.7 on the same scene - the
# bolt of samples/bolt.csg as a trilinear isosurface (for POV-Ray a 16-bit df3 density file with
# `interpolate 1`) over a reflective floor, two lights with shadows, 500x500, both with adaptive
# antialiasing at threshold 0.1 (Volt: 4 stratified samples where a neighbour differs; POV-Ray:
# +AM2 +R2). Prints the best of 3 wall times, taken in turn, and their ratio, then each image's
# distance from a 16-sample render by its own renderer (the antialiasing quality), and where the
# images are.
# Usage: bench/compare-povray.sh [BUILD_DIR] [OUT_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
out=${2:-$build/bench-povray}
command -v povray > /dev/null || { echo "compare-povray: needs POV-Ray 3.7: apt-get install povray" >&2; exit 1; }
mkdir -p "$out"
"$build/bin/volt" csg samples/bolt.csg -o "$out/bolt.vdb"
placement=$("$build/bin/volt_df3" "$out/bolt.vdb" "$out/bolt.df3")

cat > "$out/bolt.toml" <<'TOML'
[image]
width = 500
height = 500
samples = 4
adaptive = 0.1
[camera]
eye = [0, 30, -70]
look_at = [0, 14, 0]
fov = 35
[render]
max_depth = 3
background = [0.05, 0.06, 0.09]
ambient = 0.1
[[light]]
position = [80, 150, -100]
intensity = 0.8
[[light]]
position = [-120, 90, -60]
intensity = 0.5
[[object]]
volume = "bolt.vdb"
material = { color = [0.8, 0.8, 0.85], diffuse = 0.6, specular = 0.4, shininess = 40, reflection = 0.3 }
[[object]]
shape = "plane"
material = { color = [0.6, 0.6, 0.6], diffuse = 0.7, reflection = 0.4 }
TOML

# The same in POV-Ray's left-handed frame: `right -x` makes its camera right-handed like Volt's.
cat > "$out/bolt.pov" <<POV
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 4 ambient_light rgb 1 }
background { rgb <0.05, 0.06, 0.09> }
camera { perspective location <0, 30, -70> look_at <0, 14, 0> right -x up y angle 35 }
light_source { <80, 150, -100> color rgb 0.8 }
light_source { <-120, 90, -60> color rgb 0.5 }
#declare Density = function { pattern { density_file df3 "bolt.df3" interpolate 1 } }
isosurface {
    function { 0.5 - Density(x, y, z) }
    contained_by { box { 0, 1 } }
    threshold 0
    max_gradient 40
    accuracy 0.0002
    $placement
    pigment { rgb <0.8, 0.8, 0.85> }
    finish { ambient 0.06 diffuse 0.6 phong 0.4 phong_size 40 reflection 0.3 }
}
plane { y, 0 pigment { rgb 0.6 } finish { ambient 0.07 diffuse 0.7 reflection 0.4 } }
POV

source bench/best-time.sh
# Three rounds, one run of each in turn, so that a busy spell on the machine hits both alike.
vt="" pt=""
for round in 1 2 3; do
    v=$(best_time 1 "$build/bin/volt" render "$out/bolt.toml" -o "$out/volt.png")
    p=$(cd "$out" && best_time 1 povray +Ibolt.pov +Opovray.png +W500 +H500 +A0.1 +AM2 +R2 -D +FN)
    vt=$(awk -v a="$v" -v b="$vt" 'BEGIN { print (b == "" || a < b) ? a : b }')
    pt=$(awk -v a="$p" -v b="$pt" 'BEGIN { print (b == "" || a < b) ? a : b }')
done
awk -v vt="$vt" -v pt="$pt" 'BEGIN {
    printf "| command | time (s) |\n|---|---|\n"
    printf "| volt render, 500x500, adaptive 0.1, 4 samples | %.3f |\n", vt
    printf "| povray +W500 +H500 +A0.1 +AM2 +R2 | %.2f |\n", pt
    printf "| ratio povray / volt | %.1f |\n", pt / vt
}'

# Quality: each against 16 samples in every pixel from the same renderer.
sed -e 's/^samples = 4$/samples = 16/' -e '/^adaptive/d' "$out/bolt.toml" > "$out/bolt16.toml"
"$build/bin/volt" render "$out/bolt16.toml" -o "$out/volt16.png" > /dev/null 2>&1
(cd "$out" && povray +Ibolt.pov +Opovray16.png +W500 +H500 +A0.0 +AM1 +R4 -J -D +FN > /dev/null 2>&1)
echo "volt against volt at 16 samples: $("$build/bin/volt_image_error" "$out/volt.png" "$out/volt16.png")"
echo "povray against povray at 16 samples: $("$build/bin/volt_image_error" "$out/povray.png" "$out/povray16.png")"
echo "images: $out/volt.png $out/povray.png"
