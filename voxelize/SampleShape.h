#pragma once
// Volume sampling of a Shape into a sparse density grid.
//
//   volt::SampleSettings s;  s.voxelSize = 0.5;  s.filter = {volt::FilterKind::Gaussian, 2.0};
//   volt::Volume v = volt::sampleShape(shape, s);
//
// Density is computed only in the band |d| < filter radius; leaf-sized blocks wholly inside are
// stored as active tiles of value 1 (then pruned into larger tiles), blocks outside stay empty.
// Voxel (i, j, k) has its center at world (i, j, k) * voxelSize. Multithreaded (oneTBB).

#include "volume/Volume.h"
#include "voxelize/Filter.h"
#include "voxelize/Shape.h"

namespace volt {

struct SampleSettings {
    double voxelSize = 1.0;  ///< world units per voxel
    Filter filter;
    /// Refuse grids whose index box holds more leaf blocks than this (a guard, not a budget).
    double maxBlocks = 4.0e8;
};

Volume sampleShape(const Shape& shape, const SampleSettings& settings);

}  // namespace volt
