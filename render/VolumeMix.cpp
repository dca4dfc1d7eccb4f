#include "render/VolumeMix.h"

#include "render/Compositing.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

namespace volt {

namespace {

using Stretch = MixParts::Stretch;

// Composites [a, b] of the stretches that all cover it, sample by sample.
VolumeSegment together(const std::vector<const Stretch*>& active, const Ray& ray, double a, double b,
                       const std::vector<Light>& lights, const Vec3& ambient) {
    std::vector<Compositing::Sampler> samplers;
    samplers.reserve(active.size());
    double dt = std::numeric_limits<double>::infinity();
    for (const Stretch* s : active) dt = std::min(dt, samplers.emplace_back(*s->volume, ray).step());
    const int n = std::max(1, int(std::ceil((b - a) / dt)));
    dt = (b - a) / n;
    FrontToBack out;
    for (int i = 0; i < n && out.through >= 1e-3; ++i) {
        const double t = a + (i + 0.5) * dt;
        double total = 0.0;
        int opaque = 0;
        Vec3 weighted(0.0), opaqueColor(0.0);
        for (const Compositing::Sampler& sample : samplers) {
            Vec3 c;
            const double e = sample(t, lights, ambient, c);
            if (e <= 0.0) continue;
            if (std::isinf(e))
                ++opaque, opaqueColor += c;
            else
                total += e, weighted += c * e;
        }
        if (opaque == 0 && total <= 0.0) continue;
        out.add(opaque ? opaqueColor / opaque : weighted / total, opaque ? 1.0 : -std::expm1(-total * dt));
    }
    return out.result();
}

}  // namespace

VolumeSegment mixVolumes(std::span<const SeenVolume* const> volumes, const Ray& ray, double tEnd,
                         const std::vector<Light>& lights, const Vec3& ambient) {
    if (volumes.size() == 1) return volumes[0]->integrate(ray, tEnd, lights, ambient);
    MixParts parts;
    for (const SeenVolume* v : volumes) v->collect(ray, tEnd, parts);
    std::vector<MixParts::Point>& points = parts.points;
    const std::vector<Stretch>& stretches = parts.stretches;
    std::vector<double> cuts;
    for (const Stretch& s : stretches) cuts.push_back(s.t0), cuts.push_back(s.t1);
    for (const MixParts::Point& p : points) cuts.push_back(p.t);
    std::stable_sort(points.begin(), points.end(),
                     [](const MixParts::Point& a, const MixParts::Point& b) { return a.t < b.t; });
    std::sort(cuts.begin(), cuts.end());
    cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());

    FrontToBack out;
    std::size_t nextPoint = 0;
    std::vector<const Stretch*> active;
    for (std::size_t k = 0; k < cuts.size() && out.through >= 1e-3; ++k) {
        for (; nextPoint < points.size() && points[nextPoint].t <= cuts[k]; ++nextPoint)
            out.add(points[nextPoint].seen);
        if (k + 1 == cuts.size()) break;
        const double a = cuts[k], b = cuts[k + 1];
        active.clear();
        for (const Stretch& s : stretches)
            if (s.t0 <= a && b <= s.t1) active.push_back(&s);
        if (active.size() == 1)
            out.add(active[0]->volume->compositeOver(ray, a, b, lights, ambient));
        else if (active.size() > 1)
            out.add(together(active, ray, a, b, lights, ambient));
    }
    return out.result();
}

}  // namespace volt
