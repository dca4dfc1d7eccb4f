#pragma once
// The maximum (minimum) value along the ray: mode = "mip" ("minip"). Nearest: voxel by voxel,
// at the point where the ray enters the extreme voxel; trilinear: each cell's cubic maximized
// exactly; the nearer of two ties. The search runs in ray order, passing over every macrocell
// (block of the field's pyramid, on long rays) and cell whose bound is below a value the ray
// takes - where the previous ray peaked - or below the extreme so far.

#include "render/PointProjection.h"

namespace volt {

class ExtremeProjection final : public PointProjection {
public:
    enum class Extreme { Maximum, Minimum };
    ExtremeProjection(std::shared_ptr<const BrickField> field, const Affine& worldFromIndex, Extreme extreme,
                      Interpolation interpolation, TransferFunction transfer,
                      openvdb::Vec3SGrid::ConstPtr color = nullptr);

    PartsMerge partsMerge() const override { return PartsMerge::ByValue; }
    double mergeKey(double value) const override { return sign_ * value; }

private:
    double valueOver(const openvdb::Vec3d& o, const openvdb::Vec3d& d, const Spans& spans,
                     double& tAt) const override;
    double extreme(const openvdb::Vec3d& o, const openvdb::Vec3d& d, double t0, double t1, double& tAt) const;

    double sign_;  ///< 1 for the maximum, -1 for the minimum
};

}  // namespace volt
