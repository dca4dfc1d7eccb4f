#!/usr/bin/env bash
# samples/figure2-textured: the nut, the bolt and the polygon of the paper's Figure 2, dressed in
# solid textures baked into their color grids (marble, wood, granite), then ray traced.
# Usage: samples/figure2-textured/render.sh [BUILD_DIR]   (writes build/samples/figure2-textured.png)
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
build=$root/${1:-build}
volt=$build/bin/volt
here=$root/samples/figure2-textured
mkdir -p "$build/samples"
for part in nut bolt polygon; do
    [ -f "$root/samples/$part.vdb" ] || "$volt" csg "$root/samples/$part.csg" -o "$root/samples/$part.vdb"
done
"$volt" texture "$root/samples/nut.vdb" \
    'marble(scale = 7, turbulence = 1.2, direction = [1, 0.4, 0.2], colors = [[0.93, 0.92, 0.88], [0.8, 0.79, 0.77], [0.3, 0.3, 0.34]])' \
    -o "$here/nut.vdb"
"$volt" texture "$root/samples/bolt.vdb" "$here/bolt.texture" -o "$here/bolt.vdb"
"$volt" texture "$root/samples/polygon.vdb" 'mix(granite(scale = 5), [0.35, 0.45, 0.6], 0.35)' -o "$here/polygon.vdb"
"$volt" render "$here/scene.toml" -o "$build/samples/figure2-textured.png"
echo "image: $build/samples/figure2-textured.png"
