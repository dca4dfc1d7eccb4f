#!/usr/bin/env bash
# Makes the volumes of the README's gallery and renders them into docs/images/.
set -euo pipefail
cd "$(dirname "$0")"
volt=../../${1:-build}/bin/volt
"../../${1:-build}/bin/volt_bench_mesh" knot.obj > /dev/null
"$volt" voxelize knot.obj --resolution 256 -o knot.vdb
"$volt" render knot.toml -o ../../docs/images/knot.png
"$volt" csg 'thread(10, 4, 30)' --voxel-size 0.25 -o thread.vdb
"$volt" csg 'hex_prism(15, 10)' --voxel-size 0.5 -o hex.vdb
"$volt" render primitives.toml -o ../../docs/images/primitives.png
"$volt" csg 'sphere(radius=20)' --voxel-size 1 -o ../sphere/sphere.vdb
"$volt" render ../sphere/scene.toml -o ../../docs/images/sphere.png
for part in nut bolt polygon; do "$volt" csg "../$part.csg" -o "../$part.vdb"; done
"$volt" render ../figure2/scene.toml -o ../../docs/images/figure2.png
bash ../figure2-textured/render.sh "${1:-build}" > /dev/null
cp "../../${1:-build}/samples/figure2-textured.png" ../../docs/images/figure2-textured.png
"$volt" import /usr/share/mricron/templates/ch2bet.nii.gz --normalize -o ../figure1/brain.vdb
"$volt" render ../figure1/scene.toml -o ../../docs/images/figure1.png
"$volt" import /usr/share/mricron/templates/ch2.nii.gz -o ../figure10/head.vdb
"$volt" import /usr/share/mricron/templates/ch2bet.nii.gz -o ../figure10/brain.vdb
"$volt" csg 'box([220, 220, 6])' --voxel-size 1 -o ../figure10/mirror.vdb
"$volt" render ../figure10/scene.toml -o ../../docs/images/figure10.png
bash ../figure11/render.sh "${1:-build}" > /dev/null
for s in a:0 b:16 c:34 d:bond; do cp "../../${1:-build}/samples/figure11/still-${s#*:}.png" "../../docs/images/figure11-${s%%:*}.png"; done
cp "../../${1:-build}/samples/figure11/flight.mp4" ../../docs/images/figure11.mp4
bash ../parts/render.sh "${1:-build}" > /dev/null
cp "../../${1:-build}/samples/parts.png" ../../docs/images/parts.png
rm -f knot.obj
