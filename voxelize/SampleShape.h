#pragma once
// Volume sampling of a Shape into a sparse density grid.
//
//   volt::SampleSettings s;  s.voxelSize = 0.5;  s.filter = {volt::FilterKind::Gaussian, 2.0};
//   volt::Volume v = volt::sampleShape(shape, s);
//
// Density is computed only in the band |d| < filter radius (voxelize/BandSampler.h); the inside
// is stored as active tiles of value 1, the outside stays empty. Voxel (i, j, k) has its center
// at world (i, j, k) * voxelSize. Multithreaded (oneTBB).

#include "volume/Volume.h"
#include "voxelize/Filter.h"
#include "voxelize/Shape.h"

#include <optional>

namespace volt {

struct SampleSettings {
    double voxelSize = 1.0;  ///< world units per voxel
    Filter filter{};
    /// Refuse index boxes of more voxels than this: such a model is a mistake of units.
    double maxVoxels = 1.0e15;
    /// csg::sampleSolid refuses work whose grids would need more memory than this (default: 80%
    /// of the machine's).
    std::optional<double> maxMemoryBytes{};
};

/// Throws std::invalid_argument for an unbounded model or a box too large to index.
Volume sampleShape(const Shape& shape, const SampleSettings& settings);

/// The index box of the voxels within marginVoxels of a world box. Throws std::invalid_argument
/// when it is unbounded or holds more than maxVoxels voxels.
openvdb::CoordBBox bandBoxIS(const openvdb::BBoxd& boundsWS, double voxelSize, double marginVoxels,
                             double maxVoxels);

}  // namespace volt
