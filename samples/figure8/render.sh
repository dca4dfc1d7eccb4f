#!/usr/bin/env bash
# The paper's Figure 8 on computed data: the HOMO of oxirane from xcrysden-data (an XSF grid of
# 46 x 54 x 50 points), its positive values a specular, reflecting isosurface and its negative
# values volume rendered, two lights, 500x500. Prints each step's time.
#
#   samples/figure8/render.sh [BUILD]      # writes BUILD/samples/figure8.png
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
build=${1:-build}
[[ $build = /* ]] || build=$root/$build
volt=$build/bin/volt
here=$root/samples/figure8
orbital=/usr/share/doc/xcrysden/examples/XSF_Files/oxirane_homo.xsf.gz
[ -f "$orbital" ] || { echo "figure8: needs $orbital: apt-get install xcrysden-data" >&2; exit 1; }
mkdir -p "$build/samples"
label=figure8
source "$root/samples/step.sh"
step import "$volt" import "$orbital" --positive -o "$here/positive.vdb"
step import "$volt" import "$orbital" --negative -o "$here/negative.vdb"
step render "$volt" render "$here/scene.toml" -o "$build/samples/figure8.png"
echo "figure8: image $build/samples/figure8.png (the paper's took 419 s)"
