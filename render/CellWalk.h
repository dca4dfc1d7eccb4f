#pragma once
// Walking a ray through a grid cell by cell, clipping it to a box, and the trilinear interpolant
// along a ray in one cell as a cubic: what the isosurface search and the projections share.
//
//   const GridRay ray(o, d);  // once a ray, for all the stretches it walks
//   walkCells(ray, t0, t1, 0.0, [&](const openvdb::Coord& cell, double tIn, double tOut) {
//       ...; return false;  // true stops the walk
//   });

#include <openvdb/openvdb.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace volt {

// The largest integer <= x, for |x| < 2^31, without the libm call or the long SSE2 emulation that
// std::floor costs on x86-64's baseline.
inline int floorInt(double x) {
    const int i = static_cast<int>(x);  // toward zero
    return i - (x < static_cast<double>(i));
}

// A ray o + t d in a grid's index space, with the reciprocals of its direction worked out once:
// a ray crosses many macrocells and walks the cells of each in turn.
struct GridRay {
    GridRay(const openvdb::Vec3d& origin, const openvdb::Vec3d& direction) : o(origin), d(direction) {
        for (int a = 0; a < 3; ++a) inverse[a] = d[a] != 0.0 ? 1.0 / d[a] : 0.0;
    }
    openvdb::Vec3d o, d;
    double inverse[3];  ///< 1 / d on each axis, 0 where d is 0
};

// Visits the unit cells that the ray crosses for t in [t0, t1], in order: cell c spans
// [c + shift, c + 1 + shift) on each axis. visit(cell, tIn, tOut) returns true to stop.
template <typename Visit>
inline bool walkCells(const GridRay& ray, double t0, double t1, double shift, Visit visit) {
    const openvdb::Vec3d p = ray.o + ray.d * t0 - openvdb::Vec3d(shift);
    int cell[3], step[3];
    double tNext[3], tDelta[3];
    for (int a = 0; a < 3; ++a) {
        cell[a] = floorInt(p[a]);
        const double d = ray.d[a], inverse = ray.inverse[a];
        if (d > 0.0)
            step[a] = 1, tNext[a] = t0 + (cell[a] + 1 - p[a]) * inverse, tDelta[a] = inverse;
        else if (d < 0.0)
            step[a] = -1, tNext[a] = t0 + (cell[a] - p[a]) * inverse, tDelta[a] = -inverse;
        else
            step[a] = 0, tNext[a] = tDelta[a] = std::numeric_limits<double>::infinity();
    }
    // Without branches on which axis steps: for an oblique ray that choice is a coin toss, and a
    // mispredicted branch at every cell cost a quarter of the walk.
    double tx = tNext[0], ty = tNext[1], tz = tNext[2];
    int x = cell[0], y = cell[1], z = cell[2];
    double t = t0;
    while (t < t1) {
        const double tOut = std::min(std::min(tx, ty), std::min(tz, t1));
        if (visit(openvdb::Coord(x, y, z), t, tOut)) return true;
        t = tOut;
        const bool xFirst = tx < ty, bx = xFirst && tx < tz, by = !xFirst && ty < tz, bz = !bx && !by;
        tx += bx ? tDelta[0] : 0.0, ty += by ? tDelta[1] : 0.0, tz += bz ? tDelta[2] : 0.0;
        x += bx ? step[0] : 0, y += by ? step[1] : 0, z += bz ? step[2] : 0;
    }
    return false;
}

// Narrows [t0, t1] to where o + t d lies in the box [lo, hi]; false if nothing is left.
inline bool clipToBox(const openvdb::Vec3d& o, const openvdb::Vec3d& d, const openvdb::Vec3d& lo,
                      const openvdb::Vec3d& hi, double& t0, double& t1) {
    for (int a = 0; a < 3; ++a) {
        if (d[a] == 0.0) {
            if (o[a] < lo[a] || o[a] > hi[a]) return false;
            continue;
        }
        const double inverse = 1.0 / d[a];
        double ta = (lo[a] - o[a]) * inverse, tb = (hi[a] - o[a]) * inverse;
        if (ta > tb) std::swap(ta, tb);
        t0 = std::max(t0, ta);
        t1 = std::min(t1, tb);
    }
    return t0 < t1;
}

// A polynomial of degree <= 3 in s, lowest coefficient first.
struct Cubic {
    double k[4] = {0.0, 0.0, 0.0, 0.0};
    double operator()(double s) const { return ((k[3] * s + k[2]) * s + k[1]) * s + k[0]; }
    double integral(double s0, double s1) const {
        auto F = [&](double s) { return (((k[3] / 4 * s + k[2] / 3) * s + k[1] / 2) * s + k[0]) * s; };
        return F(s1) - F(s0);
    }
    /// The largest value on [s0, s1] and where it is: at an end or where the derivative vanishes.
    /// Values below `wanted` are not worth finding: where the cubic stays under it, the result
    /// is only a bound below it.
    double maxOn(double s0, double s1, double& at,
                 double wanted = -std::numeric_limits<double>::infinity()) const {
        // The Bernstein coefficients over [s0, s1], from the Taylor expansion at s0: the cubic
        // lies within their range there, and the outer two are its values at the ends. Most
        // stretches a ray takes through a cell are monotone, so the roots are seldom needed.
        const double h = s1 - s0, f0 = (*this)(s0), d1 = ((3.0 * k[3] * s0 + 2.0 * k[2]) * s0 + k[1]) * h,
                     d2 = (3.0 * k[3] * s0 + k[2]) * h * h, d3 = k[3] * h * h * h;
        constexpr double kThird = 1.0 / 3.0;
        const double b1 = f0 + d1 * kThird, b2 = f0 + (2.0 * d1 + d2) * kThird, f1 = f0 + d1 + d2 + d3;
        const double ends = std::max(f0, f1), inner = std::max(b1, b2);
        at = f0 >= f1 ? s0 : s1;
        if (inner <= ends) return ends;
        if (inner < wanted) return inner;
        double best = ends;  // at the nearer end of a tie, as `at` already says
        auto consider = [&](double s) {
            if (s >= s0 && s <= s1 && (*this)(s) > best) best = (*this)(s), at = s;
        };
        const double a = 3.0 * k[3], b = 2.0 * k[2], c = k[1];
        if (a != 0.0) {
            const double disc = b * b - 4.0 * a * c;
            if (disc >= 0.0) {
                const double r = std::sqrt(disc);
                consider((-b - r) / (2.0 * a));
                consider((-b + r) / (2.0 * a));
            }
        } else if (b != 0.0) {
            consider(-c / b);
        }
        return best;
    }
};

// The trilinear interpolant of corners c along q + s e (cell-local coordinates) as a cubic in s:
// written in the monomial basis A + Bx + Cy + Dz + Exy + Fxz + Gyz + Hxyz and expanded, its
// coefficients are the value at q, the gradient at q along e, and two products of e's components.
inline Cubic alongRay(const float c[8], const openvdb::Vec3d& q, const openvdb::Vec3d& e) {
    const double A = c[0], B = c[1] - A, C = c[2] - A, D = c[4] - A;
    const double E = double(c[3]) - c[2] - B, F = double(c[5]) - c[4] - B, G = double(c[6]) - c[4] - C;
    const double H = double(c[7]) - c[6] - c[5] + c[4] - E;
    const double x = q[0], y = q[1], z = q[2];
    const double fx = B + E * y + (F + H * y) * z, fy = C + E * x + (G + H * x) * z,
                 fz = D + F * x + (G + H * x) * y;
    Cubic f;
    f.k[0] = A + B * x + (C + E * x) * y + (D + F * x + (G + H * x) * y) * z;
    f.k[1] = fx * e[0] + fy * e[1] + fz * e[2];
    f.k[2] = e[0] * e[1] * (E + H * z) + e[0] * e[2] * (F + H * y) + e[1] * e[2] * (G + H * x);
    f.k[3] = H * e[0] * e[1] * e[2];
    return f;
}

}  // namespace volt
