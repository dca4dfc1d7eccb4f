#include "api/Voxelize.h"

#include "api/Error.h"
#include "mesh/MeshReader.h"
#include "util/Stopwatch.h"

#include <stdexcept>

namespace volt::api {

std::string Voxelized::details() const {
    return morphology ? formatReport(morphologyReport, seconds) : formatReport(report);
}

namespace {

Voxelized voxelizeSwc(const std::filesystem::path& input, const VoxelizeOptions& o) try {
    Stopwatch clock;
    MorphologySettings settings;
    settings.resolution = o.mesh.resolution;
    settings.voxelSize = o.mesh.voxelSize;
    settings.filter = o.mesh.filter;
    settings.minRadius = o.minRadius;
    Voxelized out;
    out.morphology = true;
    out.volume = voxelizeMorphology(readSwc(input), settings, &out.morphologyReport);
    out.volume.extra["source"] = input.filename().string();
    out.seconds = clock.lap();
    return out;
} catch (const std::invalid_argument& e) {  // the shape's and the sampler's, without the file
    throw std::runtime_error(input.string() + ": " + e.what());
}

}  // namespace

Voxelized voxelize(const std::filesystem::path& input, const VoxelizeOptions& o) {
    return guarded([&] {
        const VoxelizeSettings& s = o.mesh;
        if (input.extension() == ".swc") {
            if (s.shell || s.sheetThickness || s.openParts != VoxelizeSettings::OpenParts::Classify || !s.color)
                throw std::runtime_error(input.string() +
                                         ": --shell, --sheet-thickness, --no-sheets, --open-shells and --no-color "
                                         "are for meshes, not morphologies");
            return voxelizeSwc(input, o);
        }
        if (o.minRadius) throw std::runtime_error(input.string() + ": --min-radius is for SWC morphologies");
        Stopwatch clock;
        const TriangleMesh mesh = readMesh(input, MeshReadOptions{.textures = s.color});
        const double readSeconds = clock.lap();
        Voxelized out;
        out.volume = voxelizeMesh(mesh, s, input.string(), &out.report);
        out.report.readSeconds = readSeconds;
        out.seconds = readSeconds + clock.lap();
        out.decisions = formatDecisions(out.report);
        return out;
    });
}

}  // namespace volt::api
