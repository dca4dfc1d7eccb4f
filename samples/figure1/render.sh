#!/usr/bin/env bash
# samples/figure1: imports the brain of Debian's mricron-data and renders the paper's Figure 1.
# Usage: samples/figure1/render.sh [BUILD_DIR]   (writes build/samples/figure1.png)
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
build=$root/${1:-build}
brain=/usr/share/mricron/templates/ch2bet.nii.gz
[ -f "$brain" ] || { echo "figure1: needs $brain: apt-get install mricron-data" >&2; exit 1; }
mkdir -p "$build/samples"
"$build/bin/volt" import "$brain" --normalize -o "$root/samples/figure1/brain.vdb"
"$build/bin/volt" render "$root/samples/figure1/scene.toml" -o "$build/samples/figure1.png"
echo "image: $build/samples/figure1.png"
