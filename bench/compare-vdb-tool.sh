#!/usr/bin/env bash
# Whole-command comparison, in one run: `volt voxelize` against OpenVDB's
# `vdb_tool -read mesh.obj -mesh2ls dim=N` on the same OBJ at the same voxel size (both with a
# band of 3 voxels each side), at resolutions 256 and 512. The meshes: the torus knot Volt makes
# (closed and clean) and three multi-part assets from assimp-testmodels, exported to OBJ by
# `assimp export`: 2CylinderEngine (CAD: 96 parts, 13,308 open edges, every part overlapping
# another), the E-AT-AT walker (open parts) and the FZK house (IFC: walls and slabs, 930
# non-manifold edges); and, where libcgal-demo's data is installed, its armadillo (a closed scan).
# Prints the best of 3 wall times and the peak memory of each, and ratios.
# Usage: bench/compare-vdb-tool.sh [BUILD_DIR] [RESOLUTION...]
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
shift || true
resolutions=("$@")
[ ${#resolutions[@]} -eq 0 ] && resolutions=(256 512)
models=/usr/share/assimp/models
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$build/bin/volt_bench_mesh" "$work/knot.obj"
assimp export "$models/glTF2/2CylinderEngine-glTF-Binary/2CylinderEngine.glb" "$work/engine.obj" > /dev/null
assimp export "$models/Q3D/E-AT-AT.q3o" "$work/at-at.obj" > /dev/null
assimp export "$models/IFC/AC14-FZK-Haus.ifc" "$work/house.obj" -tri > /dev/null  # vdb_tool reads triangles and quads only
meshes=(knot engine at-at house)
cgal=/usr/share/doc/libcgal-dev/data.tar.gz
if [ -f "$cgal" ]; then
    tar -xzf "$cgal" -C "$work" data/meshes/armadillo.off
    assimp export "$work/data/meshes/armadillo.off" "$work/armadillo.obj" > /dev/null
    meshes+=(armadillo)
fi

source bench/best-time.sh

printf '| mesh | resolution | volt (s) | vdb_tool (s) | time ratio | volt (MiB) | vdb_tool (MiB) | memory ratio |\n'
printf '|---|---|---|---|---|---|---|---|\n'
for mesh in "${meshes[@]}"; do
    for n in "${resolutions[@]}"; do
        read -r vt vm < <(best_time_and_peak 3 "$build/bin/volt" voxelize "$work/$mesh.obj" --resolution "$n" --no-color -o "$work/volt.vdb")
        read -r ot om < <(best_time_and_peak 3 vdb_tool -read "$work/$mesh.obj" -mesh2ls dim="$n" -write "$work/vdb_tool.vdb")
        awk -v m="$mesh" -v n="$n" -v vt="$vt" -v vm="$vm" -v ot="$ot" -v om="$om" 'BEGIN {
            printf "| %s | %d | %.2f | %.2f | %.2f | %.0f | %.0f | %.2f |\n", m, n, vt, ot, vt / ot, vm / 1024, om / 1024, vm / om
        }'
    done
done
