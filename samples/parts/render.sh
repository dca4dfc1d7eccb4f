#!/usr/bin/env bash
# The parts of samples/parts/, each a .csg model: volume-sampled by `volt csg` and rendered
# together (scene.toml), 640x400. Prints each step's time.
#
#   samples/parts/render.sh [BUILD]      # writes BUILD/samples/parts.png
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
build=${1:-build}
[[ $build = /* ]] || build=$root/$build
volt=$build/bin/volt
here=$root/samples/parts
mkdir -p "$build/samples"
label=parts
source "$root/samples/step.sh"
for part in gear fitting bracket; do step "$part" "$volt" csg "$here/$part.csg" -o "$here/$part.vdb"; done
step render "$volt" render "$here/scene.toml" -o "$build/samples/parts.png"
echo "parts: image $build/samples/parts.png"
