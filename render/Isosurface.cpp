#include "render/Isosurface.h"

#include "render/CellWalk.h"
#include "render/MacrocellWalk.h"
#include "render/PacketWalk.h"

#include <openvdb/tools/Interpolation.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace volt {

using openvdb::Vec3d;

Isosurface::Isosurface(std::shared_ptr<const BrickField> field, const Affine& worldFromIndex,
                       IsosurfaceSettings settings, openvdb::Vec3SGrid::ConstPtr color)
    : field_(std::move(field)),
      indexFromWorld_(worldFromIndex.inverse()),
      settings_(settings),
      color_(std::move(color)) {
    const Vec3d lo = field_->lo().asVec3d(), hi = lo + field_->dims().asVec3d() - Vec3d(1.0);
    boundsWS_ = worldFromIndex.applyToBox(openvdb::BBoxd(lo, hi));
}

namespace {

// Regula falsi, Illinois variant, on a bracket [a, b] across which f changes sign (fa = f(a),
// fb = f(b)): the bracket shrinks from both ends, in a few evaluations where halving takes many.
// Stops on an exact zero, once narrow(a, b), or after maxIter steps; returns the root.
template <typename F, typename Narrow>
double illinois(F f, double a, double fa, double b, double fb, int maxIter, Narrow narrow) {
    int side = 0;
    for (int iter = 0; iter < maxIter && !narrow(a, b); ++iter) {
        const double m = (a * fb - b * fa) / (fb - fa);
        const double fm = f(m);
        if (fm == 0.0) return m;
        if ((fm > 0.0) == (fa > 0.0)) {
            a = m, fa = fm;
            if (side == -1) fb *= 0.5;
            side = -1;
        } else {
            b = m, fb = fm;
            if (side == 1) fa *= 0.5;
            side = 1;
        }
    }
    return 0.5 * (a + b);
}

// The first root of f in [s0, s1], if any: f is split at the roots of f' into monotone pieces,
// and the first piece whose ends differ in sign is narrowed to a few ulps by regula falsi
// (Illinois), which on a monotone cubic takes a handful of steps where halving takes forty.
// With `bracket`, the end of that piece is enough: a shadow ray only asks whether there is one.
bool firstRoot(const Cubic& f, double s0, double s1, bool bracket, double& root) {
    double cuts[4] = {s0, s1, s1, s1};
    int n = 1;
    const double a = 3.0 * f.k[3], b = 2.0 * f.k[2], c = f.k[1];
    auto cut = [&](double s) {
        if (s > s0 && s < s1) cuts[n++] = s;
    };
    if (a != 0.0) {
        const double disc = b * b - 4.0 * a * c;
        if (disc >= 0.0) {
            const double q = -0.5 * (b + std::copysign(std::sqrt(disc), b));
            double r0 = q / a, r1 = q != 0.0 ? c / q : r0;
            if (r0 > r1) std::swap(r0, r1);
            cut(r0);
            if (r1 != r0) cut(r1);
        }
    } else if (b != 0.0) {
        cut(-c / b);
    }
    cuts[n++] = s1;
    for (int i = 0; i + 1 < n; ++i) {
        double lo = cuts[i], hi = cuts[i + 1];
        double flo = f(lo);
        if (flo == 0.0) return root = lo, true;
        double fhi = f(hi);
        if ((flo > 0.0) == (fhi > 0.0)) continue;
        auto narrow = [](double a, double b) { return b - a <= 1e-12 * (1.0 + std::abs(a)); };
        root = bracket ? hi : illinois(f, lo, flo, hi, fhi, 60, narrow);
        return true;
    }
    return false;
}

}  // namespace

void Isosurface::intersectPacket(const Ray* rays, Hit* hits, const int* which, int count, bool* found) const {
    // Cut planes make a span start on a cut face, which may lie in a macrocell the walk passes
    // over (one wholly inside): such rays are traced alone.
    if (!clip.planes.empty()) return Object::intersectPacket(rays, hits, which, count, found);
    const bool inLanes = marchesInLanes();
    const Vec3d lo = field_->lo().asVec3d(), hi = lo + field_->dims().asVec3d() - Vec3d(1.0);
    PacketRay packet[kBatch];
    for (int w = 0; w < count; ++w) {
        const Ray& ray = rays[which[w]];
        PacketRay& p = packet[w];
        p.o = indexFromWorld_.apply(ray.origin), p.d = indexFromWorld_.applyLinear(ray.dir);
        p.t0 = ray.tMin, p.t1 = std::min(ray.tMax, hits[which[w]].t);
        if (!clipToBox(p.o, p.d, lo, hi, p.t0, p.t1)) p.t0 = 1.0, p.t1 = 0.0;
    }
    // The empty space in front walked once for each packet (rays r / kPacket alike) where its
    // rays are coherent enough; the others' rays from where they enter the box.
    double start[kBatch];
    for (int from = 0, to; from < count; from = to) {
        for (to = from + 1; to < count && which[to] / kPacket == which[from] / kPacket;) ++to;
        const int n = to - from;
        if (n < 4 || !packetStarts(
                         *field_, packet + from, n, [&](const BrickField::Block& b) { return passesOver(b); },
                         start + from))
            std::fill(start + from, start + to, -std::numeric_limits<double>::infinity());
    }
    if (inLanes) return marchLanes(rays, hits, which, count, packet, start, found);
    for (int w = 0; w < count; ++w)
        if (start[w] <= packet[w].t1) found[which[w]] |= intersectFrom(rays[which[w]], hits[which[w]], start[w]);
}

bool Isosurface::intersectFrom(const Ray& ray, Hit& hit, double tStart) const {
    const Vec3d oIS = indexFromWorld_.apply(ray.origin);
    const Vec3d d = indexFromWorld_.applyLinear(ray.dir);  // not unit: t is world distance
    const Vec3d lo = field_->lo().asVec3d(), hi = lo + field_->dims().asVec3d() - Vec3d(1.0);

    double t0 = std::max(ray.tMin, tStart), t1 = std::min(ray.tMax, hit.t);
    if (!clipToBox(oIS, d, lo, hi, t0, t1)) return false;

    // The macrocells along [t0, t1] whose range holds the isovalue, passing over coarser blocks
    // that do not.
    const double speed = d.length();
    March march{settings_.stepVoxels / speed, Vec3d(std::abs(d[0]), std::abs(d[1]), std::abs(d[2]))};
    const GridRay inGrid(oIS, d);
    auto search = [&](double s0, double s1) {
        return walkMacrocells(
            *field_, inGrid, s0, s1, [&](const BrickField::Block& b) { return passesOver(b); },
            [&](const BrickField::Block& m, double tIn, double tOut) {
                // A march samples a macrocell where the whole ray's does, wherever the search
                // begins or ends in it: from where the ray entered it (a part of a ray that this
                // process renders, render/Bricks.h) to where it leaves (past another object's
                // hit, or the part's end), crossings outside [tIn, tOut] passed over.
                const bool cutStart = ray.part && tIn <= s0 && clip.planes.empty(), cutEnd = tOut >= s1 && !ray.anyHit;
                Span whole{tIn, tOut};
                if (cutStart || cutEnd) {
                    const Span cell = macrocellSpan(inGrid, tIn, tOut, cutStart ? ray.tWhole : tIn);
                    if (cutStart) whole.t0 = std::min(whole.t0, cell.t0);
                    if (cutEnd) whole.t1 = std::max(whole.t1, cell.t1);
                }
                double tHit;
                if (!findCrossing(inGrid, tIn, tOut, whole, ray.anyHit, m.alongRay(march.absD), march, tHit))
                    return false;
                hit.t = tHit;
                hit.object = this;
                hit.part = -1;
                return true;
            });
    };
    const Spans kept = clip.kept(ray, t0, t1);  // world t is index t: the direction is not renormalized
    for (int i = 0; i < kept.count; ++i) {
        const int plane = kept.from[i];
        if (plane >= 0 && clip.planes[std::size_t(plane)].cap && solidAt(oIS + d * kept.t[i][0])) {
            hit.t = kept.t[i][0];  // the span begins inside the solid: on its cut face
            hit.object = this;
            hit.part = plane;
            return true;
        }
        if (search(kept.t[i][0], kept.t[i][1])) return true;
    }
    return false;
}

bool Isosurface::solidAt(const Vec3d& pIS) const {
    const double value = settings_.interpolation == Interpolation::Nearest
                             ? double(field_->voxel(int(std::lround(pIS[0])), int(std::lround(pIS[1])),
                                                    int(std::lround(pIS[2]))))
                             : field_->sample(pIS);
    return settings_.insideAbove ? value > settings_.isovalue : value < settings_.isovalue;
}

bool Isosurface::findCrossing(const GridRay& ray, double t0, double t1, Span whole, bool anyHit, float rate,
                              March& march, double& tHit) const {
    // Cells and voxels are found where they are, wherever a search begins or ends.
    if (settings_.interpolation == Interpolation::Nearest) return nearest(ray, t0, t1, tHit);
    if (settings_.method == IsoMethod::Analytic) return analytic(ray, t0, t1, anyHit, tHit);
    return bisection(ray, whole, whole.t0 < t0 ? t0 : -std::numeric_limits<double>::infinity(), t1, anyHit, rate,
                     march, tHit);
}

Isosurface::Span Isosurface::macrocellSpan(const GridRay& ray, double tIn, double tOut, double tWhole) const {
    const Vec3d lo = field_->lo().asVec3d(), hi = lo + field_->dims().asVec3d() - Vec3d(1.0);
    const Vec3d origin = field_->origin().asVec3d(), p = ray.o + ray.d * (0.5 * (tIn + tOut));
    constexpr double kSize = BrickField::kMacroSize;
    Vec3d cellLo;
    for (int a = 0; a < 3; ++a) cellLo[a] = origin[a] + kSize * std::floor((p[a] - origin[a]) / kSize);
    Span s{tWhole, std::numeric_limits<double>::infinity()};
    if (!clipToBox(ray.o, ray.d, lo, hi, s.t0, s.t1) || !clipToBox(ray.o, ray.d, cellLo, cellLo + Vec3d(kSize), s.t0, s.t1))
        return {tIn, tOut};
    return s;
}

bool Isosurface::nearest(const GridRay& ray, double t0, double t1, double& tHit) const {
    const float iso = static_cast<float>(settings_.isovalue);
    const bool above = settings_.insideAbove;
    return walkCells(ray, t0, t1, -0.5, [&](const openvdb::Coord& v, double tIn, double) {
        const float value = field_->voxel(v[0], v[1], v[2]);
        if (above ? value > iso : value < iso) return tHit = tIn, true;
        return false;
    });
}

bool Isosurface::analytic(const GridRay& ray, double t0, double t1, bool anyHit, double& tHit) const {
    const double iso = settings_.isovalue;
    const Vec3d &o = ray.o, &d = ray.d;
    return walkCells(ray, t0, t1, 0.0, [&](const openvdb::Coord& cell, double tIn, double tOut) {
        float c[8];
        field_->corners(cell[0], cell[1], cell[2], c);
        const auto [lo, hi] = std::minmax_element(c, c + 8);
        if (*lo > iso || *hi < iso) return false;
        Cubic f = alongRay(c, o + d * tIn - cell.asVec3d(), d);
        f.k[0] -= iso;
        double s;
        if (!firstRoot(f, 0.0, tOut - tIn, anyHit, s)) return false;
        tHit = tIn + s;
        return true;
    });
}

double Isosurface::refine(const GridRay& ray, double ta, double fa, double tb, double fb) const {
    const Vec3d &o = ray.o, &d = ray.d;
    const double iso = settings_.isovalue, speed = d.length();
    return illinois([&](double t) { return field_->sample(o + d * t) - iso; }, ta, fa, tb, fb, 64,
                    [&](double a, double b) { return (b - a) * speed <= settings_.epsilonVoxels; });
}

bool Isosurface::bisection(const GridRay& ray, Span span, double after, double before, bool anyHit, float rate,
                           March& march, double& tHit) const {
    const Vec3d &o = ray.o, &d = ray.d;
    const double iso = settings_.isovalue, t0 = span.t0, t1 = span.t1;
    // Strides of stepVoxels, or longer where the slope bounds say no crossing can be nearer.
    const double minStride = march.minStride, perValue = 1.0 / double(rate);
    double ta = t0, fa = t0 == march.t ? march.f : field_->sample(o + d * ta) - iso;
    while (ta < t1) {
        double tb = std::min(t1, ta + std::max(minStride, std::abs(fa) * perValue));
        double fb = field_->sample(o + d * tb) - iso;
        if ((fa > 0.0) != (fb > 0.0)) {
            if (anyHit) return tHit = tb, true;  // a crossing lies in [ta, tb]: enough for a shadow
            tHit = refine(ray, ta, fa, tb, fb);
            if (tHit > before) return false;  // beyond the search: another's
            if (tHit > after) return true;
        }
        ta = tb, fa = fb;
    }
    march.t = ta, march.f = fa;
    return false;
}

void Isosurface::surface(const Ray& ray, Hit& hit) const {
    hit.pointWS = ray.at(hit.t);
    Vec3d pIS = indexFromWorld_.apply(hit.pointWS);
    if (hit.part >= 0) {
        hit.normalWS = clip.planes[std::size_t(hit.part)].normal.unitSafe();  // a cut face looks into the cut
    } else if (settings_.interpolation == Interpolation::Nearest) {
        // The gradient at the center of the voxel the ray entered.
        const Vec3d inside = indexFromWorld_.apply(
            ray.at(hit.t + 1e-6 / std::max(1e-12, indexFromWorld_.applyLinear(ray.dir).length())));
        pIS = Vec3d(std::round(inside[0]), std::round(inside[1]), std::round(inside[2]));
    }
    if (hit.part < 0) {
        Vec3d n = indexFromWorld_.pullBackGradient(field_->gradient(pIS));
        if (settings_.insideAbove) n = -n;
        const double len = n.length();
        hit.normalWS = len > 0.0 ? n / len : -ray.dir;
    }
    hit.color = material.color;
    if (color_) {
        // An accessor that caches the path to the leaf for the 8 lookups; not registered with the
        // tree (the registered kind costs a concurrent map insert and erase, for 8 lookups).
        const openvdb::tree::ValueAccessor<const openvdb::Vec3STree, false> colors(color_->tree());
        const openvdb::Vec3s c =
            openvdb::tools::BoxSampler::sample(colors, indexFromWorld_.apply(hit.pointWS));
        hit.color = Vec3d(c[0] * hit.color[0], c[1] * hit.color[1], c[2] * hit.color[2]);
    }
}

}  // namespace volt
