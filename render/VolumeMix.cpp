#include "render/VolumeMix.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

namespace volt {

namespace {

struct Point {
    double t;
    VolumeSegment seen;
};
struct Stretch {
    double t0, t1;
    const Projection* volume;
};

// Composites [a, b] of the stretches that all cover it, sample by sample.
VolumeSegment together(const std::vector<const Stretch*>& active, const Ray& ray, double a, double b,
                       const std::vector<Light>& lights, const Vec3& ambient) {
    std::vector<Projection::Sampler> samplers;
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
        for (const Projection::Sampler& sample : samplers) {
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

VolumeSegment mixVolumes(std::span<const Projection* const> volumes, const Ray& ray, double tEnd,
                         const std::vector<Light>& lights, const Vec3& ambient) {
    if (volumes.size() == 1) return volumes[0]->integrate(ray, tEnd, lights, ambient);
    std::vector<Point> points;
    std::vector<Stretch> stretches;
    std::vector<double> cuts;
    for (const Projection* v : volumes) {
        if (v->composites()) {
            const Spans spans = v->spans(ray, tEnd);
            for (int i = 0; i < spans.count; ++i) {
                stretches.push_back({spans.t[i][0], spans.t[i][1], v});
                cuts.push_back(spans.t[i][0]), cuts.push_back(spans.t[i][1]);
            }
        } else if (double value, tAt; v->project(ray, tEnd, value, tAt)) {
            points.push_back({tAt, v->projected(ray, value, tAt)});
            cuts.push_back(tAt);
        }
    }
    std::stable_sort(points.begin(), points.end(), [](const Point& a, const Point& b) { return a.t < b.t; });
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
