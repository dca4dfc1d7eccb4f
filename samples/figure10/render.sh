#!/usr/bin/env bash
# samples/figure10: imports the head and the brain of Debian's mricron-data, voxelizes two
# mirrors, and renders the paper's Figure 10.
# Usage: samples/figure10/render.sh [BUILD_DIR]   (writes build/samples/figure10.png)
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
build=$root/${1:-build}
here=$root/samples/figure10
templates=/usr/share/mricron/templates
[ -f "$templates/ch2.nii.gz" ] || { echo "figure10: needs $templates: apt-get install mricron-data" >&2; exit 1; }
mkdir -p "$build/samples"
"$build/bin/volt" import "$templates/ch2.nii.gz" -o "$here/head.vdb"
"$build/bin/volt" import "$templates/ch2bet.nii.gz" -o "$here/brain.vdb"
"$build/bin/volt" csg 'box([220, 220, 6])' --voxel-size 1 -o "$here/mirror.vdb"
"$build/bin/volt" render "$here/scene.toml" -o "$build/samples/figure10.png"
echo "image: $build/samples/figure10.png"
