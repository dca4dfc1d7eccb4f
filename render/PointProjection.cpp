#include "render/PointProjection.h"

#include <algorithm>

namespace volt {

PointProjection::PointProjection(std::shared_ptr<const BrickField> field, const Affine& worldFromIndex,
                                 Interpolation interpolation, TransferFunction transfer,
                                 openvdb::Vec3SGrid::ConstPtr color, bool colorAtPoint)
    : SeenVolume(std::move(field), worldFromIndex, interpolation, std::move(color)),
      transfer_(std::move(transfer)),
      colorAtPoint_(colorAtPoint) {}

bool PointProjection::project(const Ray& ray, double tEnd, double& value, double& tAt) const {
    openvdb::Vec3d o, d;
    const Spans spans = segments(ray, tEnd, o, d);
    if (spans.count == 0) return false;
    value = valueOver(o, d, spans, tAt);
    return true;
}

VolumeSegment PointProjection::projected(const Ray& ray, double value, double tAt) const {
    const double a = transfer_.alpha(value);
    // Nearest: the extreme's point is where the ray enters its voxel; a nudge puts it inside.
    const double inside =
        nearest_ ? 1e-6 / std::max(1e-12, indexFromWorld_.applyLinear(ray.dir).length()) : 0.0;
    const Vec3 c = color_ && colorAtPoint_
                       ? gridColor(color_->getConstAccessor(), indexFromWorld_.apply(ray.at(tAt + inside)))
                       : transfer_.color(value);
    return {c * a, a};
}

VolumeSegment PointProjection::integrate(const Ray& ray, double tEnd, const std::vector<Light>&,
                                         const Vec3&) const {
    double value, tAt;
    if (!project(ray, tEnd, value, tAt)) return {};
    return seenOf(ray, value, tAt);
}

VolumeSegment PointProjection::seenOf(const Ray& ray, double value, double tAt) const {
    VolumeSegment seen = projected(ray, value, tAt);
    seen.key = mergeKey(value);
    return seen;
}

void PointProjection::collect(const Ray& ray, double tEnd, MixParts& parts) const {
    if (double value, tAt; project(ray, tEnd, value, tAt))
        parts.points.push_back({tAt, projected(ray, value, tAt)});
}

}  // namespace volt
