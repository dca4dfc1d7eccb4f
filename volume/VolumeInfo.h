#pragma once
// What is in a volume: the facts `volt info` prints - and, of the density, where its surface lies
// (for placing a floor under it or a camera at it: the active voxels' box includes the padding),
// and how its values are spread (for designing a transfer function).
//
//   std::vector<volt::GridInfo> grids = volt::describe(volume);            // or with InfoOptions
//   std::cout << volt::formatInfo(path, volume, grids);

#include "volume/ValueHistogram.h"
#include "volume/Volume.h"

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace volt {

struct GridInfo {
    std::string name;           ///< "density" or "color"
    std::string valueType;      ///< OpenVDB's type name: "float", "vec3s"
    openvdb::CoordBBox bboxIS;  ///< bounding box of the active voxels, index space (empty if none)
    openvdb::Vec3d voxelSizeWS;
    double minValue = 0.0;  ///< over active voxels and tiles (for vectors: of the components)
    double maxValue = 0.0;
    openvdb::Index64 activeVoxels = 0;
    openvdb::Index64 memoryBytes = 0;
    // The density only:
    std::optional<double> isovalue;  ///< where the surface was looked for
    /// Index space: the extent of the isosurface along the grid's lines (the crossings between
    /// neighbouring voxels, interpolated linearly); empty where no voxel is inside.
    openvdb::BBoxd surfaceIS;
    std::vector<std::pair<double, double>> percentiles;  ///< (percent, value) of the active values
    std::vector<openvdb::Index64> histogram;             ///< counts of equal bins over [minValue, maxValue]
};

struct InfoOptions {
    /// The surface's isovalue: none for the kind's own (0.5 for a sampled solid, 0 for a level
    /// set, none for a scan).
    std::optional<double> isovalue;
    int histogramBins = 0;  ///< 0: no histogram
};

std::vector<GridInfo> describe(const Volume& volume, const InfoOptions& options = {});

/// The density's active values over [lo, hi] as a histogram (volume/ValueHistogram.h), read
/// from the deferred leaves where the volume has them.
ValueHistogram valueHistogram(const Volume& volume, double lo, double hi);

/// The multi-line report of `volt info`.
std::string formatInfo(const std::string& path, const Volume& volume, const std::vector<GridInfo>& grids);

}  // namespace volt
