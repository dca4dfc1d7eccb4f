#pragma once
// Volume sampling of a CSG model (csg/Solid.h) into one sparse density grid, lazily: no operand
// is sampled over the whole grid. Operations act on volume-sampled densities, the paper's voxel
// CSG: union max(a, b), intersection min(a, b), difference min(a, 1 - b).
//
//   volt::SampleSettings s;  s.voxelSize = 0.25;
//   volt::Volume v = volt::csg::sampleSolid(*model, s);
//
// Primitives are evaluated where the walk needs them, from their signed distance under their
// transform; a mesh is voxelized, and a volume resampled (trilinear; a level set rebuilt and
// turned into density by the filter's profile), straight into the output's frame, each only
// over its own narrow band. Cells are classified first (inside, outside or mixed, from the
// operands' distances and tiles), so only the band of the result is evaluated voxel by voxel.
// A color grid is made when an operand has colors (a mesh's or a volume's, or color()); the
// result takes the color of the operand whose density it takes (for a difference, the first
// operand's), white where that operand has none.

#include "csg/Solid.h"
#include "voxelize/SampleShape.h"

namespace volt::csg {

/// Throws std::invalid_argument for an unbounded model or one too large to index, MeshError and
/// VolumeError from its operands.
Volume sampleSolid(const Solid& model, const SampleSettings& settings);

}  // namespace volt::csg
