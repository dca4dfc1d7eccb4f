#include "render/Compositing.h"

#include "render/BatchArray.h"
#include "render/CellWalk.h"
#include "render/MacrocellWalk.h"
#include "render/StepOpacity.h"
#include "util/CpuPath.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

namespace volt {

using openvdb::Vec3d;

Compositing::Compositing(std::shared_ptr<const BrickField> field, const Affine& worldFromIndex,
                         CompositeSettings settings, openvdb::Vec3SGrid::ConstPtr color)
    : SeenVolume(std::move(field), worldFromIndex, settings.interpolation, std::move(color)),
      settings_(std::move(settings)) {}

// The color of the composited sample at index-space point p, ray parameter t: the transfer
// function's (`transferColor`) or the color grid's, shaded by the gradient where asked.
Vec3 Compositing::colorAt(const Ray& ray, const Vec3d& p, double t, const Vec3& transferColor,
                          const std::optional<openvdb::Vec3SGrid::ConstAccessor>& colors,
                          const std::vector<Light>& lights, const Vec3& ambient) const {
    Vec3 c = colors ? gridColor(*colors, p) : transferColor;
    if (!settings_.shaded) return c;
    Vec3 n = indexFromWorld_.pullBackGradient(field_->gradient(p));
    const double len = n.length();
    Vec3 light = ambient;
    if (len > 0.0) {
        n /= len;
        const Vec3 pw = ray.at(t);
        for (const Light& l : lights) {
            const Vec3 toLight = l.type == Light::Type::Point ? (l.position - pw).unitSafe() : -l.direction;
            light += l.color * (l.intensity * std::abs(n.dot(toLight)));  // two-sided: no inside or outside
        }
    }
    return c * light;
}

double Compositing::valueAt(const Vec3d& p) const {
    if (!nearest_) return field_->sample(p);
    const openvdb::Coord v = openvdb::Coord::round(p);
    return field_->voxel(v[0], v[1], v[2]);
}

// Extinction (per unit of t) and color of the composited sample at index-space point p, ray
// parameter t: the transfer function's opacity is per voxel of path, so a step of length dt
// keeps exp(-extinction dt) = (1 - alpha)^(dt speed) of the light.
double Compositing::sampleAt(const Ray& ray, const Vec3d& p, double t, double speed,
                             const std::optional<openvdb::Vec3SGrid::ConstAccessor>& colors,
                             const std::vector<Light>& lights, const Vec3& ambient, Vec3& c) const {
    Vec3 transferColor;
    const double alpha = settings_.transfer.alphaAndColor(valueAt(p), transferColor);
    if (alpha <= 0.0) return 0.0;
    c = colorAt(ray, p, t, transferColor, colors, lights, ambient);
    return alpha >= 1.0 ? std::numeric_limits<double>::infinity() : -std::log1p(-alpha) * speed;
}

VolumeSegment Compositing::composite(const Ray& ray, const Vec3d& o, const Vec3d& d, double t0, double t1,
                                     const std::vector<Light>& lights, const Vec3& ambient) const {
    const TransferFunction& tf = settings_.transfer;
    const double speed = d.length();  // voxels per unit of t
    std::optional<openvdb::Vec3SGrid::ConstAccessor> colors;
    if (color_) colors.emplace(color_->getConstAccessor());
    FrontToBack out;
    // Samples are taken a batch at a time, across macrocells: their lookups do not wait on each
    // other, and their values, their transfer function's opacity and color, and their opacities
    // for their steps are each one vector computation (render/BatchLanes.cpp,
    // render/StepOpacity.h). They are added in ray order, up to early ray termination.
    static_assert(kOpacityBatch == BrickField::kBatch && kOpacityBatch == TransferFunction::kBatch);
    double at[kOpacityBatch] = {}, color[3][kOpacityBatch];
    float value[kOpacityBatch] = {}, alpha[kOpacityBatch] = {}, voxels[kOpacityBatch], opacity[kOpacityBatch];
    std::fill(voxels, voxels + kOpacityBatch, 1.0f);
    int count = 0;
    auto flush = [&] {
        if (nearest_)
            for (int k = 0; k < count; ++k) value[k] = float(valueAt(o + d * at[k]));
        else
            field_->samplesAlong(o, d, at, count, value);
        tf.alphaAndColors(value, count, alpha, color);
        stepOpacities(alpha, voxels, opacity);
        const int taken = count;
        count = 0;
        for (int k = 0; k < taken; ++k) {
            if (opacity[k] <= 0.0f) continue;
            const Vec3 c(color[0][k], color[1][k], color[2][k]);
            out.add(colorAt(ray, o + d * at[k], at[k], c, colors, lights, ambient), opacity[k]);
            if (out.through < 1e-3) return true;  // early ray termination
        }
        return false;
    };
    const bool ended = walkMacrocells(
        *field_, GridRay(o, d), t0, t1,
        [&](const BrickField::Block& b) { return tf.clear(b.lo, b.hi); },
        [&](const BrickField::Block&, double tIn, double tOut) {
            const int n = std::max(1, int(std::ceil((tOut - tIn) * speed / settings_.stepVoxels)));
            const double dt = (tOut - tIn) / n;
            const float step = static_cast<float>(dt * speed);  // in voxels
            for (int i = 0; i < n; ++i) {
                at[count] = tIn + (i + 0.5) * dt;
                voxels[count++] = step;
                if (count == kOpacityBatch && flush()) return true;
            }
            return false;
        });
    if (!ended && count > 0) flush();
    return out.result();
}

Spans Compositing::spans(const Ray& ray, double tEnd) const {
    Vec3d o, d;
    return segments(ray, tEnd, o, d);
}

VolumeSegment Compositing::compositeOver(const Ray& ray, double t0, double t1,
                                         const std::vector<Light>& lights, const Vec3& ambient) const {
    const Vec3d o = indexFromWorld_.apply(ray.origin), d = indexFromWorld_.applyLinear(ray.dir);
    return composite(ray, o, d, t0, t1, lights, ambient);
}

Compositing::Sampler::Sampler(const Compositing& p, const Ray& ray)
    : p_(p),
      ray_(ray),
      o_(p.indexFromWorld_.apply(ray.origin)),
      d_(p.indexFromWorld_.applyLinear(ray.dir)),
      speed_(d_.length()) {
    if (p.color_) colors_.emplace(p.color_->getConstAccessor());
}

double Compositing::Sampler::step() const { return p_.settings_.stepVoxels / speed_; }

double Compositing::Sampler::operator()(double t, const std::vector<Light>& lights, const Vec3& ambient,
                                        Vec3& color) const {
    return p_.sampleAt(ray_, o_ + d_ * t, t, speed_, colors_, lights, ambient, color);
}

VolumeSegment Compositing::integrateSpans(const Ray& ray, const Spans& spans, const Vec3d& o, const Vec3d& d,
                                          const std::vector<Light>& lights, const Vec3& ambient) const {
    FrontToBack out;
    for (int i = 0; i < spans.count && out.through > 1e-3; ++i)  // the nearer part first
        out.add(composite(ray, o, d, spans.t[i][0], spans.t[i][1], lights, ambient));
    return out.result();
}

VolumeSegment Compositing::integrate(const Ray& ray, double tEnd, const std::vector<Light>& lights,
                                     const Vec3& ambient) const {
    Vec3d o, d;
    const Spans spans = segments(ray, tEnd, o, d);
    return integrateSpans(ray, spans, o, d, lights, ambient);
}

void Compositing::integratePacket(const Ray* rays, const double* tEnd, int n, const std::vector<Light>& lights,
                                  const Vec3& ambient, VolumeSegment* seen) const {
    if (!lanesPay() || nearest_ || settings_.shaded || color_ || !field_->copies().copies)
        return SeenVolume::integratePacket(rays, tEnd, n, lights, ambient, seen);
    Vec3d o[kBatch], d[kBatch];
    double t0[kBatch], t1[kBatch];
    int which[kBatch], count = 0;
    for (int r = 0; r < n; ++r) {
        const Spans spans = segments(rays[r], tEnd[r], o[count], d[count]);
        if (spans.count == 1) {
            t0[count] = spans.t[0][0], t1[count] = spans.t[0][1], which[count++] = r;
            continue;
        }
        seen[r] = integrateSpans(rays[r], spans, o[count], d[count], lights, ambient);
    }
    if (count == 0) return;
    BatchArray<VolumeSegment> part(count);
    // A packet at a time: lanes that take another ray as they finish theirs (as the isosurface's
    // do) gained nothing here, where the lanes are 14.4 of 16 busy a step.
    for (int from = 0; from < count; from += kPacket)
        compositeLanes(o + from, d + from, t0 + from, t1 + from, std::min(kPacket, count - from),
                       part + from);
    for (int k = 0; k < count; ++k) {
        FrontToBack out;  // as integrateSpans() sums one stretch
        out.add(part[k]);
        seen[which[k]] = out.result();
    }
}

void Compositing::collect(const Ray& ray, double tEnd, MixParts& parts) const {
    const Spans kept = spans(ray, tEnd);
    for (int i = 0; i < kept.count; ++i) parts.stretches.push_back({kept.t[i][0], kept.t[i][1], this});
}

}  // namespace volt
