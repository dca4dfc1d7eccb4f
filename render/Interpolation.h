#pragma once
// How a volume's values are reconstructed between its voxels, for isosurfaces and projections
// alike: Nearest gives each voxel's value to its whole cube (the staircase), Trilinear blends the
// 8 samples around a point.

namespace volt {

enum class Interpolation { Trilinear, Nearest };

}  // namespace volt
