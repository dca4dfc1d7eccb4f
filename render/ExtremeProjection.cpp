#include "render/ExtremeProjection.h"

#include "render/CellWalk.h"
#include "render/MacrocellWalk.h"
#include "util/CpuPath.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace volt {

using openvdb::Vec3d;

ExtremeProjection::ExtremeProjection(std::shared_ptr<const BrickField> field, const Affine& worldFromIndex,
                                     Extreme extreme, Interpolation interpolation, TransferFunction transfer,
                                     openvdb::Vec3SGrid::ConstPtr color)
    : PointProjection(std::move(field), worldFromIndex, interpolation, std::move(transfer), std::move(color),
                      true),
      sign_(extreme == Extreme::Minimum ? -1.0 : 1.0) {}

double ExtremeProjection::valueOver(const Vec3d& o, const Vec3d& d, const Spans& spans, double& tAt) const {
    double value = 0.0;
    for (int i = 0; i < spans.count; ++i) {
        double t;
        const double v = extreme(o, d, spans.t[i][0], spans.t[i][1], t);
        if (i == 0 || sign_ * v > sign_ * value) value = v, tAt = t;
    }
    return value;
}

namespace {
// Where this thread's previous ray peaked: neighbouring pixels peak at nearly the same depth, so
// the value the next ray takes there is nearly its extreme (floorNear).
thread_local struct {
    const ExtremeProjection* owner = nullptr;
    double t = 0.0;
} previous;
}  // namespace

double ExtremeProjection::floorNear(const Vec3d& o, const Vec3d& d, double t0, double t1,
                                    double tNear) const {
    // Less a margin for rounding, the floor rules out only what cannot win, so the search still
    // finds the first extreme in ray order, as a full one does.
    const double sign = sign_;
    if (!(t0 < tNear && tNear < t1)) return -std::numeric_limits<double>::infinity();
    if (nearest_) {
        // That point is where the other ray entered its extreme voxel: half a voxel on, this ray
        // is most likely in the same one.
        const double t = std::min(tNear + 0.5 / d.length(), std::nextafter(t1, t0));
        const openvdb::Coord v = openvdb::Coord::round(o + d * t);
        return sign * field_->voxel(v[0], v[1], v[2]);
    }
    // The cell holding that point, and its largest value along the ray's part in it.
    const Vec3d p = o + d * tNear;
    const openvdb::Coord cell = openvdb::Coord::floor(p);
    const Vec3d q = p - cell.asVec3d();
    double s0 = t0 - tNear, s1 = t1 - tNear, s;
    float c[8];
    field_->corners(cell[0], cell[1], cell[2], c);
    double scale = 0.0;
    for (float& v : c) scale = std::max(scale, double(std::abs(v))), v = float(sign) * v;
    if (!clipToBox(q, d, Vec3d(0.0), Vec3d(1.0), s0, s1)) return -std::numeric_limits<double>::infinity();
    return alongRay(c, q, d).maxOn(s0, s1, s) - 1e-6 * scale;
}

double ExtremeProjection::extreme(const Vec3d& o, const Vec3d& d, double t0, double t1, double& tAt) const {
    const double sign = sign_;
    auto bound = [sign](const BrickField::Block& b) { return sign > 0.0 ? double(b.hi) : -double(b.lo); };
    // A value the ray takes is a floor for its extreme: blocks and cells bounded below it cannot
    // hold the extreme and are passed over.
    double floor = previous.owner == this ? floorNear(o, d, t0, t1, previous.t)
                                          : -std::numeric_limits<double>::infinity();
    double best = -std::numeric_limits<double>::infinity();
    tAt = t0;
    const GridRay ray(o, d);
    auto search = [&] {
        walkMacrocells(
            *field_, ray, t0, t1,
            [&](const BrickField::Block& b) { return bound(b) < floor || bound(b) <= best; },
            [&](const BrickField::Block&, double tIn, double tOut) {
                if (nearest_) {
                    walkCells(ray, tIn, tOut, -0.5, [&](const openvdb::Coord& cube, double vIn, double) {
                        // A point on the box's far faces belongs to the last voxel, not the one beyond.
                        const openvdb::Coord v = openvdb::Coord::maxComponent(
                            voxels_.min(), openvdb::Coord::minComponent(voxels_.max(), cube));
                        const double value = sign * field_->voxel(v[0], v[1], v[2]);
                        if (value > best) best = value, tAt = vIn;
                        return false;
                    });
                } else {
                    walkCells(ray, tIn, tOut, 0.0, [&](const openvdb::Coord& cell, double cIn, double cOut) {
                        float c[8];
                        field_->corners(cell[0], cell[1], cell[2], c);
                        if (sign < 0.0)
                            for (float& v : c) v = -v;
                        const float cellTop = std::max({c[0], c[1], c[2], c[3], c[4], c[5], c[6], c[7]});
                        if (cellTop < floor || cellTop <= best) return false;
                        // A value below the floor cannot be the extreme: the cubic is solved only if it may
                        // reach it.
                        double s;
                        const double wanted = std::max(best, floor);
                        const double value =
                            alongRay(c, o + d * cIn - cell.asVec3d(), d).maxOn(0.0, cOut - cIn, s, wanted);
                        if (value > best && value >= wanted) best = value, tAt = cIn + s;
                        return false;
                    });
                }
                return false;
            });
    };
    search();
    if (best == -std::numeric_limits<double>::infinity()) {  // the floor's point was not reached after all
        floor = best;
        search();
    }
    previous = {this, tAt};
    return sign * best;
}

void ExtremeProjection::integratePacket(const Ray* rays, const double* tEnd, int n,
                                        const std::vector<Light>& lights, const Vec3& ambient,
                                        VolumeSegment* seen) const {
    if (!lanesPay() || nearest_ || !field_->copies().copies)
        return PointProjection::integratePacket(rays, tEnd, n, lights, ambient, seen);
    Stretch lanes[kBatch];
    int which[kBatch], count = 0;
    for (int r = 0; r < n; ++r) {
        Stretch& s = lanes[count];
        const Spans spans = segments(rays[r], tEnd[r], s.o, s.d);
        if (spans.count == 1 && walksFlat(GridRay(s.o, s.d), spans.t[0][0], spans.t[0][1])) {
            s.t0 = spans.t[0][0], s.t1 = spans.t[0][1], which[count++] = r;
            continue;
        }
        seen[r] = {};
        if (spans.count == 0) continue;
        double tAt = 0.0;
        const double value = valueOver(s.o, s.d, spans, tAt);
        seen[r] = seenOf(rays[r], value, tAt);
    }
    if (count == 0) return;
    double value[kBatch], tAt[kBatch];
    double near = previous.owner == this ? previous.t : std::numeric_limits<double>::quiet_NaN();
    extremeLanes(lanes, count, near, value, tAt);
    previous = {this, near};
    for (int k = 0; k < count; ++k) seen[which[k]] = seenOf(rays[which[k]], value[k], tAt[k]);
}

}  // namespace volt
