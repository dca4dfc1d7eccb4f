#pragma once
// Cut planes: an object's `clip` removes the part of it that lies on the normal's side of every
// one of its planes together - one plane cuts away a half-space, two a wedge, three an octant
// (the paper's Figure 10 opens the head this way). Along a ray the removed part is one interval,
// so what is kept is at most two. Where a kept span begins on a plane, a surface that is solid
// there shows the plane as its cut face (a cap), unless the plane is left open.
//
//   ClipPlanes clip{{{Vec3(0, 0, 0), Vec3(-1, 0, 0)}, {Vec3(0, 0, 0), Vec3(0, 0, -1)}}};
//   Spans kept = clip.kept(ray, t0, t1);
//   for (int i = 0; i < kept.count; ++i) search(kept.t[i][0], kept.t[i][1]);

#include "render/Ray.h"

#include <algorithm>
#include <limits>
#include <vector>

namespace volt {

struct ClipPlane {
    Vec3 point;
    Vec3 normal;      ///< points into the part cut away
    bool cap = true;  ///< a solid cut by this plane shows its cut face; false: left open
};

/// Up to two intervals of t, in order, and for each the plane it begins on (-1: it begins at
/// the t0 asked for).
struct Spans {
    int count = 0;
    double t[2][2];
    int from[2] = {-1, -1};
};

struct ClipPlanes {
    std::vector<ClipPlane> planes;

    bool empty() const { return planes.empty(); }
    /// The parts of ray's [t0, t1] that the planes keep.
    Spans kept(const Ray& ray, double t0, double t1) const {
        Spans s;
        // The removed interval: where the ray is on every plane's normal side.
        double a = -std::numeric_limits<double>::infinity(), b = std::numeric_limits<double>::infinity();
        bool removes = !planes.empty();
        int bPlane = -1;
        for (std::size_t i = 0; i < planes.size(); ++i) {
            const ClipPlane& p = planes[i];
            const double side = (ray.origin - p.point).dot(p.normal), rate = ray.dir.dot(p.normal);
            if (rate == 0.0)
                removes = removes && side > 0.0;  // parallel: on the cut side throughout, or never
            else if (rate > 0.0)
                a = std::max(a, -side / rate);  // on the cut side after this t
            else if (-side / rate < b)
                b = -side / rate, bPlane = int(i);  // on the cut side before this t
        }
        if (!removes || !(a < b)) a = b = t1;  // nothing removed
        if (t0 < std::min(a, t1)) s.t[s.count][0] = t0, s.t[s.count++][1] = std::min(a, t1);
        if (std::max(b, t0) < t1) {
            s.from[s.count] = b > t0 ? bPlane : -1;
            s.t[s.count][0] = std::max(b, t0), s.t[s.count++][1] = t1;
        }
        return s;
    }
};

}  // namespace volt
