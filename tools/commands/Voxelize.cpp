// volt voxelize MESH -o OUT.vdb: a mesh volume-sampled with its colors (voxelize/VoxelizeMesh.h).
#include "tools/Command.h"
#include "util/AtomicFile.h"
#include "util/Progress.h"
#include "util/Stopwatch.h"
#include "volume/VolumeFile.h"
#include "voxelize/MeshReader.h"
#include "voxelize/VoxelizeMesh.h"

#include <cstdio>
#include <memory>

namespace volt::tools {

Command voxelizeCommand() {
    return {
        "voxelize",
        "Volume-sample a mesh (OBJ, PLY, STL, OFF, glTF) with its colors",
        {"MESH -o OUT.vdb [--resolution N | --voxel-size S] [--filter F] [--filter-radius R]",
         "[--padding P] [--shell W | --sheet-thickness W | --no-sheets]", "[--no-color] [--verbose]"},
        [](CLI::App& app) {
            struct Args {
                std::string input, output, filter = "box";
                std::optional<double> filterRadius;
                VoxelizeSettings settings;
                bool noColor = false, noSheets = false, verbose = false;
            };
            auto a = std::make_shared<Args>();
            app.add_option("mesh", a->input, "the mesh file")->required();
            app.add_option("-o,--output", a->output, "the .vdb file to write")->required();
            auto* res = app.add_option("--resolution", a->settings.resolution,
                                       "voxels along the longest side of the bounding box (default 256)")
                            ->check(CLI::Range(1, 1 << 20));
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
            app.add_flag("--no-sheets", a->noSheets,
                         "sign open sheets by the winding number too, as closed parts")
                ->excludes(shell);
            app.add_flag("--no-color", a->noColor, "do not make a color grid");
            app.add_flag("--verbose", a->verbose,
                         "print what was read, repaired and sampled, also off a terminal");
            return std::function<int()>([a] {
                VoxelizeSettings settings = a->settings;
                settings.filter.kind = filterKindFromString(a->filter);
                if (a->filterRadius) settings.filter.radius = *a->filterRadius;
                settings.color = !a->noColor;
                settings.sheets = !a->noSheets;
                checkDestination(a->output);
                Stopwatch clock;
                const TriangleMesh mesh = readMesh(a->input, MeshReadOptions{.textures = !a->noColor});
                const double readSeconds = clock.lap();
                VoxelizeReport report;
                const Volume volume = voxelizeMesh(mesh, settings, a->input, &report);
                report.readSeconds = readSeconds;
                clock.lap();
                writeVolume(volume, a->output);
                report.writeSeconds = clock.lap();
                if (a->verbose || stderrIsTerminal()) std::fputs(formatReport(report).c_str(), stderr);
                return 0;
            });
        }};
}

}  // namespace volt::tools
