#pragma once
// A point projection: one value along the ray (its maximum, its minimum, its mean), seen at one
// depth as the transfer function's color and opacity. Each mode is a class deriving from it
// that computes the value (render/ExtremeProjection.h, render/AverageProjection.h).
//
//   double value, tAt;
//   if (mip.project(ray, tEnd, value, tAt)) seen = mip.projected(ray, value, tAt);

#include "render/SeenVolume.h"
#include "render/TransferFunction.h"

#include <limits>

namespace volt {

class PointProjection : public SeenVolume {
public:
    /// `colorAtPoint`: with a color grid, the color is the grid's at the value's point (the
    /// extremes); otherwise the transfer function's (the average). The transfer function always
    /// gives the opacity.
    PointProjection(std::shared_ptr<const BrickField> field, const Affine& worldFromIndex,
                    Interpolation interpolation, TransferFunction transfer,
                    openvdb::Vec3SGrid::ConstPtr color, bool colorAtPoint);

    /// The projected value and the t where it lies; false when the ray misses the volume.
    bool project(const Ray& ray, double tEnd, double& value, double& tAt) const;
    /// What the projected value shows: its color times its opacity, and the opacity.
    VolumeSegment projected(const Ray& ray, double value, double tAt) const;

    VolumeSegment integrate(const Ray& ray, double tEnd, const std::vector<Light>& lights,
                            const Vec3& ambient) const final;
    void collect(const Ray& ray, double tEnd, MixParts& parts) const final;
    /// Not, unless a mode merges by value (then also mergeKey).
    PartsMerge partsMerge() const override { return PartsMerge::Not; }
    /// The value as the parts of one ray are merged by (render/Bricks.h: the greatest shows), or
    /// NaN where they cannot be.
    virtual double mergeKey(double) const { return std::numeric_limits<double>::quiet_NaN(); }

protected:
    /// What integrate() gives for the value at tAt on the ray: projected(), with its mergeKey().
    VolumeSegment seenOf(const Ray& ray, double value, double tAt) const;
    /// The mode's value over the kept parts of the ray o + d t (index space), and in tAt the t
    /// where it lies.
    virtual double valueOver(const openvdb::Vec3d& o, const openvdb::Vec3d& d, const Spans& spans,
                             double& tAt) const = 0;

private:
    TransferFunction transfer_;
    bool colorAtPoint_;
};

}  // namespace volt
