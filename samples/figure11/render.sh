#!/usr/bin/env bash
# The paper's Figure 11: a flight through a computed silicon crystal. The valence charge density
# of bulk silicon that Quantum ESPRESSO computed (pw.x, pp.x; quantum-espresso-data ships the
# output) is Fourier-resampled onto 32 x 32 x 96 points of 1 x 1 x 3 conventional cells and
# written as a Gaussian cube (silicon.py), imported, and rendered as a 60-frame flight at 450x450
# with a geometric polygon and two lights - as numbered frames and as a video - and as the four
# stills: three frames of the flight and a close-up of a bond less than 10 voxels across.
#
#   samples/figure11/render.sh [BUILD]      # images under BUILD/samples/figure11
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
build=$root/${1:-build}
volt=$build/bin/volt
here=$root/samples/figure11
out=$build/samples/figure11
charge=/usr/share/doc/quantum-espresso/examples/PP/example01/reference/sicharge.gz
mkdir -p "$out/frames"

/usr/bin/python3 "$here/silicon.py" "$charge" "$out/silicon.cube"
"$volt" import "$out/silicon.cube" -o "$here/silicon.vdb"
"$volt" render "$here/flight.toml" -o "$out/frames/f-%04d.png"
"$volt" render "$here/flight.toml" -o "$out/flight.mp4"
for f in 0 16 34; do
    "$volt" render "$here/flight.toml" --frames $f --samples 4 -o "$out/still-$f.png"
done
# The close-up: the bond from (0.5, 0.5, 0) a to (0.75, 0.75, 0.25) a, seen across from 3 Bohr.
"$volt" render "$here/flight.toml" --frames 0 --samples 4 --set camera.follow=false \
    --set 'camera.eye=[7.6, 7.6, -1.17]' --set 'camera.look_at=[6.375, 6.375, 1.275]' --set camera.fov=40 \
    -o "$out/still-bond.png"
echo "figure 11: $out/flight.mp4, $out/frames/, $out/still-{0,16,34,bond}.png"
