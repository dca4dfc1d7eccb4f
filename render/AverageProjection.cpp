#include "render/AverageProjection.h"

#include "render/CellWalk.h"
#include "render/MacrocellWalk.h"

namespace volt {

using openvdb::Vec3d;

AverageProjection::AverageProjection(std::shared_ptr<const BrickField> field, const Affine& worldFromIndex,
                                     Interpolation interpolation, TransferFunction transfer)
    : PointProjection(std::move(field), worldFromIndex, interpolation, std::move(transfer), nullptr, false) {}

double AverageProjection::valueOver(const Vec3d& o, const Vec3d& d, const Spans& spans, double& tAt) const {
    double sum = 0.0, length = 0.0;
    for (int i = 0; i < spans.count; ++i) {
        const double l = spans.t[i][1] - spans.t[i][0];
        sum += average(o, d, spans.t[i][0], spans.t[i][1]) * l, length += l;
    }
    tAt = spans.t[0][0];
    return sum / length;
}

double AverageProjection::average(const Vec3d& o, const Vec3d& d, double t0, double t1) const {
    double sum = 0.0;
    const GridRay ray(o, d);
    walkMacrocells(
        *field_, ray, t0, t1, [](const BrickField::Block&) { return false; },
        [&](const BrickField::Block& m, double tIn, double tOut) {
            if (m.lo == m.hi) {  // constant: no need to look inside
                sum += m.lo * (tOut - tIn);
            } else if (nearest_) {
                walkCells(ray, tIn, tOut, -0.5, [&](const openvdb::Coord& v, double vIn, double vOut) {
                    sum += field_->voxel(v[0], v[1], v[2]) * (vOut - vIn);
                    return false;
                });
            } else {
                walkCells(ray, tIn, tOut, 0.0, [&](const openvdb::Coord& cell, double cIn, double cOut) {
                    float c[8];
                    field_->corners(cell[0], cell[1], cell[2], c);
                    sum += alongRay(c, o + d * cIn - cell.asVec3d(), d).integral(0.0, cOut - cIn);
                    return false;
                });
            }
            return false;
        });
    return sum / (t1 - t0);
}

}  // namespace volt
