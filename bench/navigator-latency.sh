#!/usr/bin/env bash
# The navigator's latency on the running server (bench/navigator-latency.mjs), on the issue's two
# views: the paper's Figure 2 at 500x500 (its volumes from `make demo`) and the MRI head of
# mricron-data as a maximum-value projection at 512x512.
#   bench/navigator-latency.sh [BUILD] [STEPS]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=$root/${1:-build}
steps=${2:-100}
volt=$build/bin/volt
work=$build/bench/navigator
mkdir -p "$work"
[ -f "$root/samples/nut.vdb" ] || bash "$root/samples/demo.sh" "${1:-build}" > /dev/null
"$volt" import /usr/share/mricron/templates/ch2.nii.gz -o "$work/head.vdb"
cat > "$work/head-mip.toml" <<'TOML'
# The MRI head, a trilinear maximum-value projection seen from the side, 512x512.
[image]
width = 512
height = 512
[camera]
eye = [0, 0, -400]
look_at = [0, 0, 0]
fov = 35
[[object]]
volume = "head.vdb"
mode = "mip"
transform = { rotate = [-90, 0, 0] }
TOML
node "$root/bench/navigator-latency.mjs" "$volt" "$root/samples/figure2/scene.toml" "$steps"
node "$root/bench/navigator-latency.mjs" "$volt" "$work/head-mip.toml" "$steps"
