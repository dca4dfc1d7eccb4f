#pragma once
// The mean value along the ray: mode = "average". Exact: the voxels' lengths (nearest), or the
// integral of each cell's cubic (trilinear); over both parts of a clipped ray together. Its
// depth is where the ray enters; its color the transfer function's.

#include "render/PointProjection.h"

namespace volt {

class AverageProjection final : public PointProjection {
public:
    AverageProjection(std::shared_ptr<const BrickField> field, const Affine& worldFromIndex,
                      Interpolation interpolation, TransferFunction transfer);

private:
    double valueOver(const openvdb::Vec3d& o, const openvdb::Vec3d& d, const Spans& spans,
                     double& tAt) const override;
    double average(const openvdb::Vec3d& o, const openvdb::Vec3d& d, double t0, double t1) const;
};

}  // namespace volt
