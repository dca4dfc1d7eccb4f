#pragma once
// What is in a volume: the facts `volt info` prints.
//
//   std::vector<volt::GridInfo> grids = volt::describe(volume);
//   std::cout << volt::formatInfo(path, volume, grids);

#include "volume/Volume.h"

#include <string>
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
};

std::vector<GridInfo> describe(const Volume& volume);

/// The multi-line report of `volt info`.
std::string formatInfo(const std::string& path, const Volume& volume, const std::vector<GridInfo>& grids);

}  // namespace volt
