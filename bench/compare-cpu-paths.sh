#!/usr/bin/env bash
# Whole commands, in one run: `volt render` on each vector path this CPU runs (VOLT_CPU,
# util/CpuPath.h), as time beyond start-up against the baseline path's, and camera rays per
# second per core (one core: taskset) on an isosurface, a composite and a MIP. Scenes, 600x600
# one ray a pixel, on inputs the project did not make:
# - statue: libcgal-demo's armadillo voxelized by `volt voxelize --resolution 256`, two lights
#   with shadows, a reflective floor;
# - composite, mip: the MRI head of mricron-data (ch2), composited and its maximum projected.
# Start-up is the same command at 2x2 (the volume read, the scene built, one tile traced).
# Usage: bench/compare-cpu-paths.sh [BUILD_DIR] [OUT_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
out=${2:-$build/bench-cpu-paths}
volt=$(realpath "$build/bin/volt")
cgal=/usr/share/doc/libcgal-dev/data.tar.gz
head=/usr/share/mricron/templates/ch2.nii.gz
[ -f "$cgal" ] || { echo "compare-cpu-paths: needs libcgal-demo" >&2; exit 1; }
[ -f "$head" ] || { echo "compare-cpu-paths: needs mricron-data" >&2; exit 1; }
mkdir -p "$out"
tar -xzf "$cgal" -C "$out" data/meshes/armadillo.off
"$volt" voxelize "$out/data/meshes/armadillo.off" --resolution 256 -o "$out/statue.vdb" > /dev/null
"$volt" import "$head" -o "$out/head.vdb" > /dev/null

common='[image]
width = 600
height = 600'
cat > "$out/statue.toml" <<TOML
$common
[camera]
eye = [60, 90, -300]
look_at = [0, 15, 0]
fov = 40
[render]
max_depth = 2
background = [0.05, 0.06, 0.09]
ambient = 0.1
[[light]]
position = [200, 300, -400]
intensity = 0.8
[[light]]
position = [-300, 100, -200]
intensity = 0.5
[[object]]
volume = "statue.vdb"
material = { color = [0.85, 0.8, 0.7], diffuse = 0.8, specular = 0.2, shininess = 20 }
[[object]]
shape = "plane"
point = [0, -55.5, 0]
material = { color = [0.6, 0.6, 0.6], diffuse = 0.7, reflection = 0.4 }
TOML
# Camera rays alone: no lights, no floor, no secondary rays.
cat > "$out/camera-iso.toml" <<TOML
$common
[camera]
eye = [60, 90, -300]
look_at = [0, 15, 0]
fov = 40
[render]
max_depth = 0
ambient = 1
[[object]]
volume = "statue.vdb"
TOML
for mode in composite mip; do
    cat > "$out/$mode.toml" <<TOML
$common
[camera]
eye = [-330, 150, -400]
look_at = [0, 0, 20]
fov = 35
[render]
background = [0.02, 0.02, 0.05]
ambient = 0.2
[[light]]
position = [-300, 300, -300]
intensity = 0.9
[[object]]
volume = "head.vdb"
mode = "$mode"
transform = { rotate = [-90, 0, 0] }
transfer = [[0, 0, 0, 0, 0], [40, 0.9, 0.7, 0.6, 0.0], [60, 0.95, 0.8, 0.7, 0.05], [100, 0.9, 0.6, 0.6, 0.2], [254, 1, 1, 1, 0.6]]
TOML
done
cp "$out/composite.toml" "$out/camera-composite.toml"
cp "$out/mip.toml" "$out/camera-mip.toml"

source bench/best-time.sh
widest=$("$volt" --version | sed -n 's/.*vector path \([a-z0-9]*\).*/\1/p')
paths=()
for p in baseline sse4 avx2 avx512; do
    paths+=("$p")
    [ "$p" = "$widest" ] && break
done
# Time beyond start-up of a scene on a path, best of 3 each; any further words go before volt
# (taskset -c 0: one core).
beyond() {
    local path=$1 scene=$2 full tiny
    shift 2
    full=$(VOLT_CPU=$path best_time 3 "$@" "$volt" render "$out/$scene.toml" -o "$out/$scene-$path.png")
    tiny=$(VOLT_CPU=$path best_time 3 "$@" "$volt" render "$out/$scene.toml" --width 2 --height 2 -o "$out/tiny.png")
    awk -v a="$full" -v b="$tiny" 'BEGIN { printf "%.4f", a - b }'
}
printf "| scene | %s |\n|---|%s\n" "$(IFS='|'; echo "${paths[*]}" | sed 's/|/ | /g')" "$(printf -- '---|%.0s' "${paths[@]}")"
for scene in statue composite mip; do
    row="| $scene, s beyond start-up (ratio to baseline)"
    base=""
    for p in "${paths[@]}"; do
        t=$(beyond "$p" "$scene")
        [ -z "$base" ] && base=$t
        row+=" | $t ($(awk -v a="$t" -v b="$base" 'BEGIN { printf "%.2f", a / b }'))"
    done
    echo "$row |"
done
for scene in camera-iso camera-composite camera-mip; do
    row="| $scene, camera rays/s on one core"
    for p in "${paths[@]}"; do
        row+=" | $(awk -v t="$(beyond "$p" "$scene" taskset -c 0)" 'BEGIN { printf "%.2fM", 360000 / t / 1e6 }')"
    done
    echo "$row |"
done
for p in "${paths[@]}"; do
    cmp -s "$out/statue-baseline.png" "$out/statue-$p.png" || echo "statue: $p's image differs from baseline's"
    cmp -s "$out/composite-baseline.png" "$out/composite-$p.png" || echo "composite: $p's image differs from baseline's"
    cmp -s "$out/mip-baseline.png" "$out/mip-$p.png" || echo "mip: $p's image differs from baseline's"
done
echo "images: $out"
