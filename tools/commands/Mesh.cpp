// volt mesh IN.vdb -o OUT.obj|OUT.ply|OUT.glb: a volume's isosurface as a triangle mesh for other tools
// (api/Meshes.h).
#include "api/Meshes.h"
#include "api/Volumes.h"
#include "tools/Command.h"

#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>

namespace volt::tools {

Command meshCommand() {
    return {"mesh",
            "Write a volume's isosurface as a triangle mesh (OBJ, PLY, glTF) with its colors, for other tools",
            {"IN.vdb -o OUT.obj|OUT.ply|OUT.glb [--isovalue V] [--adaptivity A] [--no-color] [--verbose]"},
            [](CLI::App& app) {
                struct Args {
                    std::string input, output;
                    std::optional<double> isovalue;
                    double adaptivity = 0.0;
                    bool noColor = false, verbose = false;
                };
                auto a = std::make_shared<Args>();
                app.add_option("volume", a->input, "the .vdb file")->required();
                app.add_option("-o,--output", a->output,
                               "the mesh to write: .obj, .ply (binary), .glb or .gltf (its buffer embedded)")
                    ->required()
                    ->check(kFileName);
                app.add_option("--isovalue", a->isovalue,
                               "the surface (default: 0.5 for a sampled solid, 0 for a level set; a scan needs one)");
                app.add_option("--adaptivity", a->adaptivity,
                               "0 to 1: merge the polygons of flat regions, fewer triangles (default 0: one a voxel)")
                    ->check(CLI::Range(0.0, 1.0).description(""));
                app.add_flag("--no-color", a->noColor, "leave the color grid's colors out");
                app.add_flag("--verbose", a->verbose, "print the mesh's size");
                return std::function<int()>([a] {
                    if (a->isovalue && !std::isfinite(*a->isovalue))
                        throw CLI::ValidationError("--isovalue", "must be a finite number");
                    if (!(a->adaptivity >= 0.0 && a->adaptivity <= 1.0))  // CLI11's range lets nan through
                        throw CLI::ValidationError("--adaptivity", "must be between 0 and 1");
                    IsosurfaceMeshOptions options;
                    options.isovalue = a->isovalue;
                    options.adaptivity = a->adaptivity;
                    options.color = !a->noColor;
                    const api::MeshCounts n = api::writeIsosurface(a->input, a->output, options);
                    if (a->verbose) std::printf("%zu vertices, %zu triangles\n", n.vertices, n.triangles);
                    return 0;
                });
            },
            {"volt mesh nut.vdb -o nut.ply                 # for Blender or a slicer, with its colors",
             "volt mesh head.vdb -o skin.obj --isovalue 45  # a scan's surface",
             "volt mesh part.vdb -o part.obj --adaptivity 0.3 --no-color",
             "volt mesh model.vdb -o model.glb                # glTF for the web or Blender"}};
}

}  // namespace volt::tools
