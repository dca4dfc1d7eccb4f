#!/usr/bin/env bash
# `mpirun volt render` against one process: the paper's Figure 2 at 1200x1200 (4 samples), one
# thread a rank, best of 3 wall times each, whole commands (mpirun's start-up included):
# one process, one rank under mpirun, and 2 (and, with RANKS="2 4", more) ranks dealing tiles;
# then the same animation (an orbit of 8 frames at 600x600) with --distribute frames. The ratios
# are against the one process. As root Open MPI needs OMPI_ALLOW_RUN_AS_ROOT(_CONFIRM)=1, set here.
# Usage: bench/compare-mpi.sh [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
build=$(cd "${1:-build}" && pwd)
read -r -a ranks <<< "${RANKS:-2}"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
source bench/best-time.sh
volt=$build/bin/volt
scene=samples/figure2/scene.toml
mpi() { mpirun --quiet --oversubscribe -np "$@"; }
for part in nut bolt polygon; do  # Figure 2's volumes, as make demo builds them
    [ -f samples/$part.vdb ] || "$volt" csg samples/$part.csg -o samples/$part.vdb > /dev/null
done

one=$(best_time 3 "$volt" render $scene -o "$work/one.png" --width 1200 --height 1200 --threads 1)
printf '| Figure 2, 1200x1200, one thread a rank | wall (s) | ratio to one process |\n|---|---|---|\n'
printf '| one process | %.3f | 1 |\n' "$one"
t=$(best_time 3 mpi 1 "$volt" render $scene -o "$work/m1.png" --width 1200 --height 1200 --threads 1)
awk -v t="$t" -v o="$one" 'BEGIN { printf "| mpirun, 1 rank | %.3f | %.2f |\n", t, t / o }'
for n in "${ranks[@]}"; do
    t=$(best_time 3 mpi "$n" "$volt" render $scene -o "$work/m$n.png" --width 1200 --height 1200 --threads 1)
    cmp -s "$work/one.png" "$work/m$n.png" && same="same bytes" || same="DIFFERENT"
    awk -v n="$n" -v t="$t" -v o="$one" -v s="$same" 'BEGIN { printf "| mpirun, %d ranks, tiles (%s) | %.3f | %.2f |\n", n, s, t, t / o }'
done

# The animation: Figure 2 circled by its camera.
sed "s|\"\.\./|\"$PWD/samples/|g; s/^eye = .*/orbit = { center = [0, 12, 0], radius = 110, height = 30, degrees = 90 }/; s/^look_at.*//" \
    $scene > "$work/orbit.toml"
printf '[animation]\nframes = 8\n' >> "$work/orbit.toml"
mkdir -p "$work/f1" "$work/fn"
one=$(best_time 3 "$volt" render "$work/orbit.toml" -o "$work/f1/f-%d.png" --width 600 --height 600 --threads 1)
printf '\n| 8 frames at 600x600, one thread a rank | wall (s) | ratio to one process |\n|---|---|---|\n'
printf '| one process | %.3f | 1 |\n' "$one"
for n in "${ranks[@]}"; do
    t=$(best_time 3 mpi "$n" "$volt" render "$work/orbit.toml" -o "$work/fn/f-%d.png" --width 600 --height 600 \
        --threads 1 --distribute frames)
    awk -v n="$n" -v t="$t" -v o="$one" 'BEGIN { printf "| mpirun, %d ranks, frames | %.3f | %.2f |\n", n, t, t / o }'
done
