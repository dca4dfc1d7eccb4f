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
    /// Where lanesPay() (util/CpuPath.h), trilinear over copied bricks, the rays whose part in
    /// the volume is one stretch of a flat walk (render/MacrocellWalk.h) are searched together,
    /// one in each vector lane (render/ExtremeLanes.cpp); the others, and every ray elsewhere,
    /// one at a time. The same results.
    void integratePacket(const Ray* rays, const double* tEnd, int n, const std::vector<Light>& lights,
                         const Vec3& ambient, VolumeSegment* seen) const override;

private:
    double valueOver(const openvdb::Vec3d& o, const openvdb::Vec3d& d, const Spans& spans,
                     double& tAt) const override;
    /// The extreme over [t0, t1] of the ray o + d t (index space), and in tAt where it lies.
    double extreme(const openvdb::Vec3d& o, const openvdb::Vec3d& d, double t0, double t1, double& tAt) const;
    /// A floor for the extreme (times sign_) on [t0, t1] from a value the ray takes near tNear,
    /// where another ray (a neighbour) peaked: blocks and cells bounded below it cannot hold the
    /// extreme. -infinity where tNear is outside (t0, t1) or NaN.
    double floorNear(const openvdb::Vec3d& o, const openvdb::Vec3d& d, double t0, double t1,
                     double tNear) const;
    /// A stretch of a ray to search, index space.
    struct Stretch {
        openvdb::Vec3d o, d;
        double t0, t1;
    };
    /// extreme() of each of the count <= kBatch stretches into value[k] and tAt[k], in AVX-512
    /// lanes: trilinear over copied bricks, flat walks only. near: where a ray before
    /// them peaked (NaN: none), for their floors; on return, where the last one searched peaked.
    void extremeLanes(const Stretch* rays, int count, double& near, double* value, double* tAt) const;

    double sign_;  ///< 1 for the maximum, -1 for the minimum
};

}  // namespace volt
