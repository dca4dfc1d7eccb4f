#include "render/SeenVolume.h"

#include "render/CellWalk.h"

#include <openvdb/tools/Interpolation.h>

#include <algorithm>

namespace volt {

using openvdb::Vec3d;

SeenVolume::SeenVolume(std::shared_ptr<const BrickField> field, const Affine& worldFromIndex,
                       Interpolation interpolation, openvdb::Vec3SGrid::ConstPtr color)
    : field_(std::move(field)),
      indexFromWorld_(worldFromIndex.inverse()),
      nearest_(interpolation == Interpolation::Nearest),
      color_(std::move(color)) {
    // The active voxels: their cubes for nearest reconstruction, their samples for trilinear.
    const Vec3d lo = field_->lo().asVec3d() + Vec3d(1.0),
                hi = field_->lo().asVec3d() + field_->dims().asVec3d() - Vec3d(2.0);
    voxels_ = openvdb::CoordBBox(openvdb::Coord::round(lo), openvdb::Coord::round(hi));
    const double pad = nearest_ ? 0.5 : 0.0;
    boxLo_ = lo - Vec3d(pad), boxHi_ = hi + Vec3d(pad);
    boundsWS_ = worldFromIndex.applyToBox(openvdb::BBoxd(boxLo_, boxHi_));
}

Vec3 SeenVolume::gridColor(const openvdb::Vec3SGrid::ConstAccessor& colors, const Vec3d& pIS) const {
    const openvdb::Vec3s c = nearest_ ? colors.getValue(openvdb::Coord::round(pIS))
                                      : openvdb::tools::BoxSampler::sample(colors, pIS);
    return Vec3(c[0], c[1], c[2]);
}

Spans SeenVolume::segments(const Ray& ray, double tEnd, Vec3d& o, Vec3d& d) const {
    o = indexFromWorld_.apply(ray.origin);
    d = indexFromWorld_.applyLinear(ray.dir);  // not unit: t is world distance
    double t0 = ray.tMin, t1 = std::min(ray.tMax, tEnd);
    if (!clipToBox(o, d, boxLo_, boxHi_, t0, t1)) return {};
    return clip.kept(ray, t0, t1);
}

}  // namespace volt
