// volt voxelize MESH -o OUT.vdb: a mesh volume-sampled with its colors (voxelize/VoxelizeMesh.h),
// or a traced neuron (.swc) as the union of its tapered segments (voxelize/Morphology.h).
#include "tools/Command.h"
#include "util/AtomicFile.h"
#include "util/InputChecks.h"
#include "util/Progress.h"
#include "util/Stopwatch.h"
#include "volume/VolumeFile.h"
#include "mesh/MeshReader.h"
#include "voxelize/Morphology.h"
#include "voxelize/SampleShape.h"
#include "voxelize/VoxelizeMesh.h"

#include <cstdio>
#include <memory>
#include <stdexcept>

namespace volt::tools {
namespace {

// An SWC morphology: its voxel size from the resolution, thin neurites raised to minRadius
// (default: 0.75 voxel, the thinnest tube whose 0.5 surface the box filter keeps).
void voxelizeSwc(const std::string& input, const std::string& output, const VoxelizeSettings& settings,
                 std::optional<double> minRadius, bool verbose) try {
    Stopwatch clock;
    const Morphology cell = readSwc(input);
    const openvdb::BBoxd box = cell.bounds();  // the grid ignores --min-radius
    const double h =
        settings.voxelSize.value_or(box.extents()[box.maxExtent()] / settings.resolution.value_or(256));
    const MorphologyShape shape(cell, minRadius.value_or(0.75 * h));
    const double bytes = shape.areaBound() * (2.0 * settings.filter.radius + 1.0) / (h * h) * 40.0;
    if (const std::string why = tooMuchMemory(bytes); !why.empty())
        throw std::invalid_argument("at voxel size " + shortNumber(h) + " the volume " + why +
                                    "; use a coarser --resolution or a larger --voxel-size");
    SampleSettings sampling;
    sampling.voxelSize = h;
    sampling.filter = settings.filter;
    Volume volume = sampleShape(shape, sampling);
    volume.extra["source"] = std::filesystem::path(input).filename().string();
    writeVolume(volume, output);
    if (verbose || stderrIsTerminal())
        std::fprintf(stderr,
                     "volt: %zu points in %zu tree(s), %.0f long; %zu raised to the minimum radius; "
                     "voxel size %g, %llu active voxels; %.2f s\n",
                     cell.points.size(), cell.trees(), cell.length(), shape.thickened(), h,
                     static_cast<unsigned long long>(volume.density->activeVoxelCount()), clock.lap());
} catch (const std::invalid_argument& e) {  // the shape's and the sampler's, without the file
    throw std::runtime_error(input + ": " + e.what());
}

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
                checkDestination(a->output);
                if (std::filesystem::path(a->input).extension() == ".swc") {
                    if (a->settings.shell || a->settings.sheetThickness || a->noSheets || a->openShells || a->noColor)
                        throw std::runtime_error(
                            a->input +
                            ": --shell, --sheet-thickness, --no-sheets, --open-shells and --no-color are "
                            "for meshes, not morphologies");
                    voxelizeSwc(a->input, a->output, settings, a->minRadius, a->verbose);
                    return 0;
                }
                if (a->minRadius)
                    throw std::runtime_error(a->input + ": --min-radius is for SWC morphologies");
                Stopwatch clock;
                const TriangleMesh mesh = readMesh(a->input, MeshReadOptions{.textures = !a->noColor});
                const double readSeconds = clock.lap();
                VoxelizeReport report;
                const Volume volume = voxelizeMesh(mesh, settings, a->input, &report);
                report.readSeconds = readSeconds;
                clock.lap();
                writeVolume(volume, a->output);
                report.writeSeconds = clock.lap();
                std::fputs(formatDecisions(report).c_str(), stderr);
                if (a->verbose || stderrIsTerminal()) std::fputs(formatReport(report).c_str(), stderr);
                return 0;
            });
        }};
}

}  // namespace volt::tools
