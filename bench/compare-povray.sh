#!/usr/bin/env bash
# Whole-command comparisons, in one run: `volt render` against POV-Ray 3.7 on three scenes of
# different kinds, each the same in both (for POV-Ray the volume a 16-bit df3 density file with
# `interpolate 1`, a level set mapped linearly so that its zero is the df3's 0.5; bench/Df3Export.cpp):
# - bolt: the CSG bolt of samples/bolt.csg over a reflective floor, two lights with shadows,
#   adaptive antialiasing at threshold 0.1 (Volt: 4 stratified samples where a neighbour
#   differs; POV-Ray: +AM2 +R2);
# - statue: a scanned statue, libcgal-demo's armadillo (52,000 triangles) voxelized by
#   `volt voxelize --resolution 256`, two lights with shadows, one sample a pixel;
# - levelset: the same mesh made a level set by another tool, `vdb_tool -mesh2ls dim=256`,
#   rendered at its zero (Volt's default for a level set), as the statue.
# - floor: another mesh, libcgal-demo's bull voxelized at 256, two lights with shadows and a
#   reflective floor, one sample a pixel (the kind of scene the project had not been measured on).
# All 500x500. Prints for each the best of 3 wall times, taken in turn, and their ratio; then the
# bolt's images' distances from 16-sample renders by their own renderers (the antialiasing
# quality), and where the images are. Without libcgal-demo the torus knot of bench/BenchMesh.cpp
# stands in for the armadillo.
# Usage: bench/compare-povray.sh [BUILD_DIR] [OUT_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
out=${2:-$build/bench-povray}
command -v povray > /dev/null || { echo "compare-povray: needs POV-Ray 3.7: apt-get install povray" >&2; exit 1; }
command -v vdb_tool > /dev/null || { echo "compare-povray: needs vdb_tool: apt-get install libopenvdb-tools" >&2; exit 1; }
mkdir -p "$out"
cgal=/usr/share/doc/libcgal-dev/data.tar.gz
if [ -f "$cgal" ]; then
    tar -xzf "$cgal" -C "$out" data/meshes/armadillo.off
    assimp export "$out/data/meshes/armadillo.off" "$out/statue.obj" > /dev/null
    eye="0, 21.5, -330" look="0, 21.5, 0"
else
    "$build/bin/volt_bench_mesh" "$out/statue.obj" > /dev/null
    eye="0, 30, -110" look="3, 0, 0"
fi
"$build/bin/volt" csg samples/bolt.csg -o "$out/bolt.vdb" > /dev/null
"$build/bin/volt" voxelize "$out/statue.obj" --resolution 256 -o "$out/statue.vdb" > /dev/null
vdb_tool -read "$out/statue.obj" -mesh2ls dim=256 -write "$out/levelset.vdb" > /dev/null 2>&1

# The bolt. POV-Ray's frame is left-handed: `right -x` makes its camera right-handed like Volt's.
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
    accuracy 0.0002
    $("$build/bin/volt_df3" "$out/bolt.vdb" "$out/bolt.df3")
    pigment { rgb <0.8, 0.8, 0.85> }
    finish { ambient 0.06 diffuse 0.6 phong 0.4 phong_size 40 reflection 0.3 }
}
plane { y, 0 pigment { rgb 0.6 } finish { ambient 0.07 diffuse 0.7 reflection 0.4 } }
POV

# The statue and the level set: one matte object, two lights with shadows, no floor.
for name in statue levelset; do
    cat > "$out/$name.toml" <<TOML
[image]
width = 500
height = 500
[camera]
eye = [$eye]
look_at = [$look]
fov = 40
[render]
max_depth = 1
background = [0.05, 0.06, 0.09]
ambient = 0.1
[[light]]
position = [200, 300, -400]
intensity = 0.8
[[light]]
position = [-300, 100, -200]
intensity = 0.5
[[object]]
volume = "$name.vdb"
material = { color = [0.85, 0.8, 0.7], diffuse = 0.8, specular = 0.2, shininess = 20 }
TOML
    cat > "$out/$name.pov" <<POV
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 2 ambient_light rgb 1 }
background { rgb <0.05, 0.06, 0.09> }
camera { perspective location <$eye> look_at <$look> right -x up y angle 40 }
light_source { <200, 300, -400> color rgb 0.8 }
light_source { <-300, 100, -200> color rgb 0.5 }
#declare Density = function { pattern { density_file df3 "$name.df3" interpolate 1 } }
isosurface {
    function { 0.5 - Density(x, y, z) }
    contained_by { box { 0, 1 } }
    threshold 0
    accuracy 0.0002
    $("$build/bin/volt_df3" "$out/$name.vdb" "$out/$name.df3")
    pigment { rgb <0.85, 0.8, 0.7> }
    finish { ambient 0.1 diffuse 0.8 phong 0.2 phong_size 20 }
}
POV
done

# A mesh the other scenes do not use, over a reflective floor: libcgal-demo's bull (or, without
# that package, the knot) voxelized at 256, two lights with shadows, one sample a pixel.
if [ -f "$cgal" ]; then
    tar -xzf "$cgal" -C "$out" data/meshes/bull.off
    "$build/bin/volt" voxelize "$out/data/meshes/bull.off" --resolution 256 -o "$out/floor.vdb" > /dev/null
    feye="0.45, 0.45, -1.5" flook="0, -0.05, 0" fy=-0.352 lights="[2, 3, -4]|[-3, 1, -2]"
else
    cp "$out/statue.vdb" "$out/floor.vdb"
    feye="$eye" flook="$look" fy=-40 lights="[200, 300, -400]|[-300, 100, -200]"
fi
l1=${lights%|*} l2=${lights#*|}
cat > "$out/floor.toml" <<TOML
[image]
width = 500
height = 500
[camera]
eye = [$feye]
look_at = [$flook]
fov = 40
[render]
max_depth = 2
background = [0.05, 0.06, 0.09]
ambient = 0.1
[[light]]
position = $l1
intensity = 0.8
[[light]]
position = $l2
intensity = 0.5
[[object]]
volume = "floor.vdb"
material = { color = [0.85, 0.8, 0.7], diffuse = 0.8, specular = 0.2, shininess = 20 }
[[object]]
shape = "plane"
point = [0, $fy, 0]
material = { color = [0.6, 0.6, 0.6], diffuse = 0.7, reflection = 0.4 }
TOML
cat > "$out/floor.pov" <<POV
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 3 ambient_light rgb 1 }
background { rgb <0.05, 0.06, 0.09> }
camera { perspective location <$feye> look_at <$flook> right -x up y angle 40 }
light_source { <${l1//[\[\]]/}> color rgb 0.8 }
light_source { <${l2//[\[\]]/}> color rgb 0.5 }
#declare Density = function { pattern { density_file df3 "floor.df3" interpolate 1 } }
isosurface {
    function { 0.5 - Density(x, y, z) }
    contained_by { box { 0, 1 } }
    threshold 0
    accuracy 0.0002
    $("$build/bin/volt_df3" "$out/floor.vdb" "$out/floor.df3")
    pigment { rgb <0.85, 0.8, 0.7> }
    finish { ambient 0.1 diffuse 0.8 phong 0.2 phong_size 20 }
}
plane { y, $fy pigment { rgb 0.6 } finish { ambient 0.07 diffuse 0.7 reflection 0.4 } }
POV

source bench/best-time.sh
printf '| scene | volt render (s) | povray (s) | ratio povray / volt |\n|---|---|---|---|\n'
for name in bolt statue levelset floor; do
    aa="-A"
    [ "$name" = bolt ] && aa="+A0.1 +AM2 +R2"
    # Three rounds, one run of each in turn, so that a busy spell on the machine hits both alike.
    vt="" pt=""
    for round in 1 2 3; do
        v=$(best_time 1 "$build/bin/volt" render "$out/$name.toml" -o "$out/$name-volt.png")
        # shellcheck disable=SC2086 # $aa is several flags
        p=$(cd "$out" && best_time 1 povray +I$name.pov +O$name-povray.png +W500 +H500 $aa -D +FN)
        vt=$(awk -v a="$v" -v b="$vt" 'BEGIN { print (b == "" || a < b) ? a : b }')
        pt=$(awk -v a="$p" -v b="$pt" 'BEGIN { print (b == "" || a < b) ? a : b }')
    done
    awk -v n="$name" -v vt="$vt" -v pt="$pt" 'BEGIN { printf "| %s | %.3f | %.2f | %.1f |\n", n, vt, pt, pt / vt }'
done

# The bolt's quality: each against 16 samples in every pixel from the same renderer.
sed -e 's/^samples = 4$/samples = 16/' -e '/^adaptive/d' "$out/bolt.toml" > "$out/bolt16.toml"
"$build/bin/volt" render "$out/bolt16.toml" -o "$out/bolt-volt16.png" > /dev/null 2>&1
(cd "$out" && povray +Ibolt.pov +Obolt-povray16.png +W500 +H500 +A0.0 +AM1 +R4 -J -D +FN > /dev/null 2>&1)
echo "bolt, volt against volt at 16 samples: $("$build/bin/volt_image_error" "$out/bolt-volt.png" "$out/bolt-volt16.png")"
echo "bolt, povray against povray at 16 samples: $("$build/bin/volt_image_error" "$out/bolt-povray.png" "$out/bolt-povray16.png")"
echo "images: $out/{bolt,statue,levelset,floor}-{volt,povray}.png"
