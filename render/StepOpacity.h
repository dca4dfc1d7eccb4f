#pragma once
// The opacity of a step of compositing for a batch of samples at once, in the widest vector unit
// the CPU has (util/CpuPath.h): a transfer function's opacity alpha is per voxel of path, so a
// step `voxels` long lets (1 - alpha)^voxels of the light behind pass, and takes
//   1 - (1 - alpha)^voxels = 1 - 2^(voxels * log2(1 - alpha))
// Single precision, by polynomials (relative error below 2e-7, far under a step of an 8-bit
// pixel), where the library's double expm1 and log1p were a third of a composite render's time.
//
//   float alpha[kOpacityBatch], voxels[kOpacityBatch], opacity[kOpacityBatch];
//   volt::stepOpacities(alpha, voxels, opacity);         // on the path in use (util/CpuPath.h)

#include "util/CpuPath.h"

namespace volt {

/// Samples in a batch: every path computes the same batch, so that the images are equal.
constexpr int kOpacityBatch = 16;

/// opacity[k] = 1 - (1 - alpha[k])^voxels[k] for all kOpacityBatch k: 0 where alpha <= 0, 1
/// where alpha >= 1. voxels > 0. The same bits on every path.
void stepOpacities(CpuPath path, const float* alpha, const float* voxels, float* opacity);
inline void stepOpacities(const float* alpha, const float* voxels, float* opacity) {
    stepOpacities(cpuPath(), alpha, voxels, opacity);
}

}  // namespace volt
