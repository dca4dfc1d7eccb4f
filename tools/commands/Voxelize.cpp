// volt voxelize MESH -o OUT.vdb: a mesh volume-sampled with its colors, or a traced neuron (.swc)
// as the union of its tapered segments (api/Voxelize.h).
#include "api/Voxelize.h"
#include "api/Volumes.h"
#include "mesh/MeshReader.h"
#include "tools/Command.h"
#include "util/Progress.h"
#include "util/Stopwatch.h"

#include <cstdio>
#include <memory>

namespace volt::tools {
namespace {

// "OBJ, PLY, STL, OFF, glTF": the mesh formats' table (mesh/MeshReader.cpp).
std::string meshFormatNames() {
    std::string names;
    for (const MeshFormat& f : meshFormats()) names += (names.empty() ? "" : ", ") + std::string(f.name);
    return names;
}

}  // namespace

Command voxelizeCommand() {
    return {
        "voxelize",
        "Volume-sample a mesh (" + meshFormatNames() + ") with its colors, or a neuron morphology (SWC)",
        {"MESH -o OUT.vdb [--resolution N | --voxel-size S] [--filter F] [--filter-radius R]",
         "[--padding P] [--shell W | --sheet-thickness W | --no-sheets | --open-shells]",
         "[--no-color] [--min-radius R] [--verbose]"},
        [](CLI::App& app) {
            struct Args {
                std::string input, output, filter = "box";
                std::optional<double> filterRadius;
                VoxelizeSettings settings;
                bool noColor = false, noSheets = false, openShells = false, verbose = false;
                std::optional<double> minRadius;
            };
            auto a = std::make_shared<Args>();
            app.add_option("mesh", a->input, "the mesh file, or a traced neuron (.swc)")->required();
            app.add_option("-o,--output", a->output, "the .vdb file to write")->required()->check(kFileName);
            auto* res = app.add_option("--resolution", a->settings.resolution,
                                       "voxels along the longest side of the bounding box (default 256)")
                            ->check(wholeNumberIn(1, 1 << 20));
            app.add_option("--voxel-size", a->settings.voxelSize, "world units per voxel")
                ->check(kPositive)
                ->excludes(res);
            app.add_option("--filter", a->filter,
                           "volume-sampling filter: box, tent or gaussian (default box)")
                ->check(CLI::IsMember({"box", "tent", "gaussian"}));
            app.add_option("--filter-radius", a->filterRadius, "filter radius in voxels (default 3)")
                ->check(kPositive);
            app.add_option("--padding", a->settings.paddingVoxels,
                           "voxels computed around the bounding box (default: filter radius + 1)")
                ->check(kNonNegative);
            auto* shell =
                app.add_option(
                       "--shell", a->settings.shell,
                       "make every face a shell this thick (world units), centered on it: a hollow object")
                    ->check(kPositive);
            app.add_option("--sheet-thickness", a->settings.sheetThickness,
                           "thickness of the shells that open sheets become (world units; default: the "
                           "thinnest that stays "
                           "closed, 2.4 voxels with the box filter)")
                ->check(kPositive)
                ->excludes(shell);
            auto* noSheets = app.add_flag("--no-sheets", a->noSheets,
                                          "fill open sheets by the winding number too, as solids")
                                 ->excludes(shell);
            app.add_flag("--open-shells", a->openShells,
                         "make every part with holes a shell, solids with holes too (default: only sheets)")
                ->excludes(shell)
                ->excludes(noSheets);
            app.add_flag("--no-color", a->noColor, "do not make a color grid");
            app.add_option("--min-radius", a->minRadius,
                           "SWC: raise thinner neurites to this radius (world units; default 0.75 voxel, 0 "
                           "for the radii as traced)")
                ->check(kNonNegative);
            app.add_flag("--verbose", a->verbose,
                         "print what was read, repaired and sampled, also off a terminal");
            return std::function<int()>([a] {
                VoxelizeSettings settings = a->settings;
                settings.filter.kind = filterKindFromString(a->filter);
                if (a->filterRadius) settings.filter.radius = *a->filterRadius;
                settings.color = !a->noColor;
                if (a->noSheets) settings.openParts = VoxelizeSettings::OpenParts::Solids;
                if (a->openShells) settings.openParts = VoxelizeSettings::OpenParts::Shells;
                api::checkOutput(a->output);
                api::VoxelizeOptions options{settings, a->minRadius};
                api::Voxelized v = api::voxelize(a->input, options);
                Stopwatch clock;
                api::writeVolume(v.volume, a->output);
                v.report.writeSeconds = clock.lap();
                v.seconds += v.report.writeSeconds;
                std::fputs(v.decisions.c_str(), stderr);
                if (a->verbose || stderrIsTerminal()) std::fputs(v.details().c_str(), stderr);
                return 0;
            });
        },
        {"volt voxelize bunny.obj -o bunny.vdb                     # 256 voxels along the longest side",
         "volt voxelize engine.glb -o engine.vdb --voxel-size 0.5 --no-color",
         "volt voxelize lamp.stl -o lamp.vdb --shell 0.4            # hollow, 0.4 units thick",
         "volt voxelize cell.swc -o cell.vdb --voxel-size 0.2       # a traced neuron"}};
}

}  // namespace volt::tools
