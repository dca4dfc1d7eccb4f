#include "voxelize/VoxelizeMorphology.h"

#include "util/InputChecks.h"
#include "voxelize/SampleShape.h"

#include <cstdio>
#include <stdexcept>

namespace volt {

Volume voxelizeMorphology(const Morphology& cell, const MorphologySettings& settings, MorphologyReport* report) {
    const openvdb::BBoxd box = cell.bounds();  // the grid ignores minRadius
    const double h =
        settings.voxelSize.value_or(box.extents()[box.maxExtent()] / settings.resolution.value_or(256));
    const MorphologyShape shape(cell, settings.minRadius.value_or(0.75 * h));
    const double bytes = shape.areaBound() * (2.0 * settings.filter.radius + 1.0) / (h * h) * 40.0;
    if (const std::string why = tooMuchMemory(bytes); !why.empty())
        throw std::invalid_argument("at voxel size " + shortNumber(h) + " the volume " + why +
                                    "; use a coarser --resolution or a larger --voxel-size");
    SampleSettings sampling;
    sampling.voxelSize = h;
    sampling.filter = settings.filter;
    Volume volume = sampleShape(shape, sampling);
    if (report)
        *report = {cell.points.size(), cell.trees(),     shape.thickened(), cell.length(), h,
                   volume.density->activeVoxelCount()};
    return volume;
}

std::string formatReport(const MorphologyReport& r, double seconds) {
    char line[300];
    std::snprintf(line, sizeof line,
                  "volt: %zu points in %zu tree(s), %.0f long; %zu raised to the minimum radius; "
                  "voxel size %g, %llu active voxels; %.2f s\n",
                  r.points, r.trees, r.length, r.thickened, r.voxelSize,
                  static_cast<unsigned long long>(r.activeVoxels), seconds);
    return line;
}

}  // namespace volt
