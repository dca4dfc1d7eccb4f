#!/usr/bin/env bash
# The paper's Figure 9 on traced data: the pyramidal cell of NEURON's pyramid.nrn (the neuron
# package), converted to SWC by NEURON itself (nrn2swc.hoc), voxelized at 1.5 um (275 x 803 x 109
# voxels, about the paper's 384 x 256 x 200) and rendered as an isosurface that casts its shadow
# on a geometric plane, two lights, 500x500. Prints each step's time.
#
#   samples/figure9/render.sh [BUILD]      # writes BUILD/samples/figure9.png
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
build=${1:-build}
[[ $build = /* ]] || build=$root/$build
volt=$build/bin/volt
here=$root/samples/figure9
cell=/usr/share/nrn/demo/pyramid.nrn
[ -f "$cell" ] && command -v nrniv > /dev/null || { echo "figure9: needs $cell and nrniv: apt-get install neuron" >&2; exit 1; }
mkdir -p "$build/samples"
label=figure9
source "$root/samples/step.sh"
convert() {  # NEURON prints a banner-less "0" per section and a DISPLAY warning: shown only on failure
    local log
    log=$(cd "$here" && nrniv -nobanner -c 'strdef src, dst' -c "src = \"$cell\"" -c "dst = \"$build/samples/figure9-cell.swc\"" \
        nrn2swc.hoc 2>&1) || { echo "$log" >&2; return 1; }
}
step convert convert
step voxelize "$volt" voxelize "$build/samples/figure9-cell.swc" -o "$here/cell.vdb" --voxel-size 1.5
step render "$volt" render "$here/scene.toml" -o "$build/samples/figure9.png"
echo "figure9: image $build/samples/figure9.png (the paper's took 276 s)"
