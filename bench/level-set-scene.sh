# Sourced by the comparison scripts that render a mesh's level set the way `vdb_render -shader
# diffuse` does: libcgal-demo's armadillo (52,000 triangles; the torus knot of bench/BenchMesh.cpp
# where that package is not installed).
#   level_set_mesh WORK BUILD   writes WORK/mesh.obj and sets mesh, eye and look (x,y,z)
#   level_set WORK DIM          WORK/ls.vdb: the mesh by `vdb_tool -mesh2ls dim=DIM`
#   level_set_scene WORK PX     WORK/scene.toml: ls.vdb at PXxPX from eye to look, fov 40, one
#                               ray a pixel, a directional light along the view axis (vdb_render's
#                               headlight), diffuse shading, no shadows
level_set_mesh() {
    local cgal=/usr/share/doc/libcgal-dev/data.tar.gz
    if [ -f "$cgal" ]; then
        tar -xzf "$cgal" -C "$1" data/meshes/armadillo.off
        assimp export "$1/data/meshes/armadillo.off" "$1/mesh.obj" > /dev/null
        mesh=armadillo eye="0,21.5,-330" look="0,21.5,0"
    else
        "$2/bin/volt_bench_mesh" "$1/mesh.obj" > /dev/null
        mesh=knot eye="0,30,-110" look="3,0,0"
    fi
}

level_set() {
    vdb_tool -read "$1/mesh.obj" -mesh2ls dim="$2" -write "$1/ls.vdb" > /dev/null 2>&1
}

level_set_scene() {
    cat > "$1/scene.toml" <<TOML
[image]
width = $2
height = $2
[camera]
eye = [$eye]
look_at = [$look]
fov = 40
[render]
max_depth = 0
ambient = 0
[[light]]
type = "directional"
direction = [0, 0, 1]  # along the view axis, as vdb_render's headlight
[[object]]
volume = "ls.vdb"
receive_shadows = false
material = { color = [1, 1, 1], diffuse = 1 }
TOML
}
