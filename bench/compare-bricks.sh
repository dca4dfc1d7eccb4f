#!/usr/bin/env bash
# `mpirun volt render --distribute bricks` against one process, whole commands, one thread a rank
# (oversubscribed on a small machine; the one process also one thread): the peak memory of each rank and of the one process
# (GNU time's maximum resident set), the wall times, the images' largest difference, and what
# crossed the network (--verbose). Two scenes:
#  - libcgal-demo's armadillo as a level set of dim SIZE (2048; bench/level-set-scene.sh, as
#    bench/render-scaling.sh makes it), 1500x1500, one directional light;
#  - mricron-data's ch2 resampled to 512x512x400 (bench/resampled-mri.py),
#    composited with gradient shading at 800x800; then under `ulimit -v LIMIT` KiB (1200000) for
#    the one process and for each rank.
# Usage: bench/compare-bricks.sh [BUILD_DIR]; RANKS=4 SIZE=2048 LIMIT=1200000 to change.
set -euo pipefail
cd "$(dirname "$0")/.."
build=$(cd "${1:-build}" && pwd)
ranks=${RANKS:-4} size=${SIZE:-2048} limit=${LIMIT:-1200000}
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
volt=$build/bin/volt

source bench/level-set-scene.sh
level_set_mesh "$work" "$build"
level_set "$work" "$size"
level_set_scene "$work" 1500
mv "$work/scene.toml" "$work/ls.toml"

/usr/bin/python3 bench/resampled-mri.py "$work/big.nii"
"$volt" import "$work/big.nii" -o "$work/mri.vdb" > /dev/null
cat > "$work/mri.toml" <<TOML
[image]
width = 800
height = 800
[camera]
eye = [-330, 150, -400]
look_at = [0, 0, 20]
fit = true
[render]
background = [0.02, 0.02, 0.05]
ambient = 0.2
[[light]]
position = [-300, 300, -300]
intensity = 0.9
[[object]]
volume = "mri.vdb"
mode = "composite"
shading = "gradient"
transfer = { map = "bone", range = ["5%", "99%"] }
TOML

# largest channel difference of two 8-bit images, and how many pixels differ
differ() {
    /usr/bin/python3 - "$1" "$2" <<'PY'
import sys, numpy as np
from PIL import Image
a, b = (np.asarray(Image.open(f).convert('RGBA')).astype(int) for f in sys.argv[1:])
d = np.abs(a - b).max(axis=2)
print(f"largest difference {d.max()}/255, {int((d > 0).sum())} pixels differ")
PY
}
span() { sort -n | awk 'NR == 1 { lo = $1 } { hi = $1 } END { printf "%.0f-%.0f", lo / 1024, hi / 1024 }'; }

for scene in ls mri; do
    t0=$EPOCHREALTIME
    /usr/bin/time -f %M -o "$work/one.mem" "$volt" render "$work/$scene.toml" -o "$work/one.png" --threads 1 > /dev/null 2>&1
    one=$(awk -v a="$t0" -v b="$EPOCHREALTIME" 'BEGIN { print b - a }')
    t0=$EPOCHREALTIME
    mpirun --quiet --oversubscribe -np "$ranks" sh -c \
        "/usr/bin/time -f %M -o $work/rank.\$OMPI_COMM_WORLD_RANK.mem $volt render $work/$scene.toml -o $work/bricks.png \
         --distribute bricks --threads 1 --verbose" > "$work/verbose.txt" 2>&1
    many=$(awk -v a="$t0" -v b="$EPOCHREALTIME" 'BEGIN { print b - a }')
    peak=$(cat "$work/one.mem")
    printf '\n%s: one process %.2f s, %.0f MiB; %d ranks in bricks %.2f s, %s MiB a rank (%s of one process); %s\n' \
        "$scene" "$one" "$(awk -v m="$peak" 'BEGIN { print m / 1024 }')" "$ranks" "$many" \
        "$(cat "$work"/rank.*.mem | span)" \
        "$(cat "$work"/rank.*.mem | sort -n | awk -v p="$peak" 'NR == 1 { lo = $1 } { hi = $1 } END { printf "%.2f-%.2f", lo / p, hi / p }')" \
        "$(differ "$work/one.png" "$work/bricks.png")"
    grep -h "MB of ray parts\|cut into" "$work/verbose.txt" | sed 's/^/  /'
done

printf '\nunder ulimit -v %s KiB (the composite):\n' "$limit"
(ulimit -v "$limit"; "$volt" render "$work/mri.toml" -o "$work/u1.png" --threads 1 > /dev/null 2> "$work/u1.err") &&
    echo "  one process: rendered" || echo "  one process: $(head -c 200 "$work/u1.err")"
mpirun --quiet --oversubscribe -np "$ranks" sh -c "ulimit -v $limit; exec $volt render $work/mri.toml -o $work/u4.png \
    --distribute bricks --threads 1" > /dev/null 2> "$work/u4.err" &&
    echo "  $ranks ranks: rendered" || echo "  $ranks ranks: $(head -c 200 "$work/u4.err")"
