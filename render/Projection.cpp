#include "render/Projection.h"

#include "render/CellWalk.h"
#include "render/MacrocellWalk.h"

#include <openvdb/tools/Interpolation.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

namespace volt {

using openvdb::Vec3d;

Projection::Projection(std::shared_ptr<const BrickField> field, const Affine& worldFromIndex,
                       ProjectionSettings settings, openvdb::Vec3SGrid::ConstPtr color)
    : field_(std::move(field)),
      indexFromWorld_(worldFromIndex.inverse()),
      settings_(std::move(settings)),
      nearest_(settings_.interpolation == Interpolation::Nearest),
      color_(std::move(color)) {
    // The active voxels: their cubes for nearest reconstruction, their samples for trilinear.
    const Vec3d lo = field_->lo().asVec3d() + Vec3d(1.0),
                hi = field_->lo().asVec3d() + field_->dims().asVec3d() - Vec3d(2.0);
    voxels_ = openvdb::CoordBBox(openvdb::Coord::round(lo), openvdb::Coord::round(hi));
    const double pad = nearest_ ? 0.5 : 0.0;
    boxLo_ = lo - Vec3d(pad), boxHi_ = hi + Vec3d(pad);
    for (int n = 0; n < 8; ++n)
        boundsWS_.expand(worldFromIndex.apply(Vec3d(
            n & 1 ? boxHi_[0] : boxLo_[0], n & 2 ? boxHi_[1] : boxLo_[1], n & 4 ? boxHi_[2] : boxLo_[2])));
}

Vec3 Projection::gridColor(const openvdb::Vec3SGrid::ConstAccessor& colors, const Vec3d& pIS) const {
    const openvdb::Vec3s c = nearest_ ? colors.getValue(openvdb::Coord::round(pIS))
                                      : openvdb::tools::BoxSampler::sample(colors, pIS);
    return Vec3(c[0], c[1], c[2]);
}

Spans Projection::segments(const Ray& ray, double tEnd, Vec3d& o, Vec3d& d) const {
    o = indexFromWorld_.apply(ray.origin);
    d = indexFromWorld_.applyLinear(ray.dir);  // not unit: t is world distance
    double t0 = ray.tMin, t1 = std::min(ray.tMax, tEnd);
    if (!clipToBox(o, d, boxLo_, boxHi_, t0, t1)) return {};
    return clip.kept(ray, t0, t1);
}

double Projection::extreme(const Vec3d& o, const Vec3d& d, double t0, double t1, double& tAt) const {
    const double sign = settings_.mode == ProjectionMode::Minimum ? -1.0 : 1.0;
    auto bound = [sign](const BrickField::Block& b) { return sign > 0.0 ? double(b.hi) : -double(b.lo); };
    // A value the ray takes is a floor for its extreme: blocks and cells bounded below it cannot
    // hold the extreme and are passed over. Neighbouring pixels peak at nearly the same depth, so
    // the value where this thread's previous ray peaked is nearly the extreme. Less a margin for
    // rounding, the floor rules out only what cannot win, so the search still finds the first
    // extreme in ray order, as a full one does.
    thread_local struct {
        const Projection* owner = nullptr;
        double t = 0.0;
    } previous;
    double floor = -std::numeric_limits<double>::infinity();
    if (previous.owner == this && t0 < previous.t && previous.t < t1) {
        if (nearest_) {
            // That point is where the previous ray entered its extreme voxel: half a voxel on,
            // this ray is most likely in the same one.
            const double t = std::min(previous.t + 0.5 / d.length(), std::nextafter(t1, t0));
            const openvdb::Coord v = openvdb::Coord::round(o + d * t);
            floor = sign * field_->voxel(v[0], v[1], v[2]);
        } else {  // the cell holding that point, and its largest value along the ray's part in it
            const Vec3d p = o + d * previous.t;
            const openvdb::Coord cell = openvdb::Coord::floor(p);
            const Vec3d q = p - cell.asVec3d();
            double s0 = t0 - previous.t, s1 = t1 - previous.t, s;
            float c[8];
            field_->corners(cell[0], cell[1], cell[2], c);
            double scale = 0.0;
            for (float& v : c) scale = std::max(scale, double(std::abs(v))), v = float(sign) * v;
            if (clipToBox(q, d, Vec3d(0.0), Vec3d(1.0), s0, s1))
                floor = alongRay(c, q, d).maxOn(s0, s1, s) - 1e-6 * scale;
        }
    }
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

double Projection::average(const Vec3d& o, const Vec3d& d, double t0, double t1) const {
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

// Extinction (per unit of t) and color of the composited sample at index-space point p, ray
// parameter t: the transfer function's opacity is per voxel of path, so a step of length dt
// keeps exp(-extinction dt) = (1 - alpha)^(dt speed) of the light.
double Projection::sampleAt(const Ray& ray, const Vec3d& p, double t, double speed,
                            const std::optional<openvdb::Vec3SGrid::ConstAccessor>& colors,
                            const std::vector<Light>& lights, const Vec3& ambient, Vec3& c) const {
    const TransferFunction& tf = settings_.transfer;
    const openvdb::Coord v = openvdb::Coord::round(p);
    const double value = nearest_ ? field_->voxel(v[0], v[1], v[2]) : field_->sample(p);
    const double alpha = tf.alpha(value);
    if (alpha <= 0.0) return 0.0;
    c = colors ? gridColor(*colors, p) : tf.color(value);
    if (settings_.shaded) {
        Vec3 n = indexFromWorld_.pullBackGradient(field_->gradient(p));
        const double len = n.length();
        Vec3 light = ambient;
        if (len > 0.0) {
            n /= len;
            const Vec3 pw = ray.at(t);
            for (const Light& l : lights) {
                const Vec3 toLight =
                    l.type == Light::Type::Point ? (l.position - pw).unitSafe() : -l.direction;
                light +=
                    l.color * (l.intensity * std::abs(n.dot(toLight)));  // two-sided: no inside or outside
            }
        }
        c = c * light;
    }
    return alpha >= 1.0 ? std::numeric_limits<double>::infinity() : -std::log1p(-alpha) * speed;
}

VolumeSegment Projection::composite(const Ray& ray, const Vec3d& o, const Vec3d& d, double t0, double t1,
                                    const std::vector<Light>& lights, const Vec3& ambient) const {
    const TransferFunction& tf = settings_.transfer;
    const double speed = d.length();  // voxels per unit of t
    std::optional<openvdb::Vec3SGrid::ConstAccessor> colors;
    if (color_) colors.emplace(color_->getConstAccessor());
    FrontToBack out;
    walkMacrocells(
        *field_, GridRay(o, d), t0, t1,
        [&](const BrickField::Block& b) { return tf.maxAlpha(b.lo, b.hi) <= 0.0; },
        [&](const BrickField::Block&, double tIn, double tOut) {
            const int n = std::max(1, int(std::ceil((tOut - tIn) * speed / settings_.stepVoxels)));
            const double dt = (tOut - tIn) / n;
            for (int i = 0; i < n; ++i) {
                const double t = tIn + (i + 0.5) * dt;
                Vec3 c;
                const double extinction = sampleAt(ray, o + d * t, t, speed, colors, lights, ambient, c);
                if (extinction <= 0.0) continue;
                out.add(c, -std::expm1(-extinction * dt));
                if (out.through < 1e-3) return true;  // early ray termination
            }
            return false;
        });
    return out.result();
}

bool Projection::project(const Ray& ray, double tEnd, double& value, double& tAt) const {
    Vec3d o, d;
    const Spans spans = segments(ray, tEnd, o, d);
    if (spans.count == 0) return false;
    if (settings_.mode == ProjectionMode::Average) {  // the mean over both parts together
        double sum = 0.0, length = 0.0;
        for (int i = 0; i < spans.count; ++i) {
            const double l = spans.t[i][1] - spans.t[i][0];
            sum += average(o, d, spans.t[i][0], spans.t[i][1]) * l, length += l;
        }
        value = sum / length, tAt = spans.t[0][0];
        return true;
    }
    const double sign = settings_.mode == ProjectionMode::Minimum ? -1.0 : 1.0;
    for (int i = 0; i < spans.count; ++i) {
        double t;
        const double v = extreme(o, d, spans.t[i][0], spans.t[i][1], t);
        if (i == 0 || sign * v > sign * value) value = v, tAt = t;
    }
    return true;
}

VolumeSegment Projection::projected(const Ray& ray, double value, double tAt) const {
    const double a = settings_.transfer.alpha(value);
    const bool atPoint = color_ && settings_.mode != ProjectionMode::Average;
    // Nearest: the extreme's point is where the ray enters its voxel; a nudge puts it inside.
    const double inside =
        nearest_ ? 1e-6 / std::max(1e-12, indexFromWorld_.applyLinear(ray.dir).length()) : 0.0;
    const Vec3 c = atPoint
                       ? gridColor(color_->getConstAccessor(), indexFromWorld_.apply(ray.at(tAt + inside)))
                       : settings_.transfer.color(value);
    return {c * a, a};
}

Spans Projection::spans(const Ray& ray, double tEnd) const {
    Vec3d o, d;
    return segments(ray, tEnd, o, d);
}

VolumeSegment Projection::compositeOver(const Ray& ray, double t0, double t1,
                                        const std::vector<Light>& lights, const Vec3& ambient) const {
    const Vec3d o = indexFromWorld_.apply(ray.origin), d = indexFromWorld_.applyLinear(ray.dir);
    return composite(ray, o, d, t0, t1, lights, ambient);
}

Projection::Sampler::Sampler(const Projection& p, const Ray& ray)
    : p_(p),
      ray_(ray),
      o_(p.indexFromWorld_.apply(ray.origin)),
      d_(p.indexFromWorld_.applyLinear(ray.dir)),
      speed_(d_.length()) {
    if (p.color_) colors_.emplace(p.color_->getConstAccessor());
}

double Projection::Sampler::step() const { return p_.settings_.stepVoxels / speed_; }

double Projection::Sampler::operator()(double t, const std::vector<Light>& lights, const Vec3& ambient,
                                       Vec3& color) const {
    return p_.sampleAt(ray_, o_ + d_ * t, t, speed_, colors_, lights, ambient, color);
}

VolumeSegment Projection::integrate(const Ray& ray, double tEnd, const std::vector<Light>& lights,
                                    const Vec3& ambient) const {
    if (settings_.mode != ProjectionMode::Composite) {
        double value, tAt;
        return project(ray, tEnd, value, tAt) ? projected(ray, value, tAt) : VolumeSegment{};
    }
    Vec3d o, d;
    const Spans spans = segments(ray, tEnd, o, d);
    FrontToBack out;
    for (int i = 0; i < spans.count && out.through > 1e-3; ++i)  // the nearer part first
        out.add(composite(ray, o, d, spans.t[i][0], spans.t[i][1], lights, ambient));
    return out.result();
}

}  // namespace volt
