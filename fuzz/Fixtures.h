#pragma once
// Small real files in the scratch folder for fuzzed scenes and models to name: sphere.vdb (a
// sampled sphere of radius 4 with a color grid), nonfinite.vdb (the same with a NaN and a -inf
// voxel and a NaN color, as another tool might write), cube.obj (a closed cube of side 8),
// ramp.tf (a transfer function) and checker.png (an 8x8 image).

#include "volume/Volume.h"

namespace volt::fuzz {

/// Writes the fixtures once per process.
void writeFixtures();
/// The sphere of sphere.vdb.
const Volume& smallSphere();

}  // namespace volt::fuzz
