#pragma once
// How well the 0.5 isosurface of a trilinearly interpolated density reproduces a known surface:
// for each exact surface point q with outward normal n, the crossing of the density along
// q + t n (bisection) gives the position error t, and the gradient there (central differences of
// the trilinear field, as the renderer computes it) gives the normal error. Shared by the tests
// and by the filter-accuracy measurement in bench/.

#include <openvdb/openvdb.h>
#include <openvdb/tools/Interpolation.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace volt::test {

struct SurfacePoint {
    openvdb::Vec3d point, normal;  ///< world space; normal unit, outward
};

struct SurfaceError {
    double rmsVoxels = 0, maxVoxels = 0;       ///< position error along the normal
    double meanAngleDeg = 0, maxAngleDeg = 0;  ///< normal error
};

using TrilinearSampler = openvdb::tools::GridSampler<openvdb::FloatGrid, openvdb::tools::BoxSampler>;

/// Where along sp.point + t sp.normal (|t| within 3 voxels) the density crosses 0.5: t, world
/// units, positive when the surface lies outside the point.
inline double surfaceOffset(const TrilinearSampler& sampler, double h, const SurfacePoint& sp) {
    double lo = -3.0 * h, hi = 3.0 * h;  // density falls along +n
    for (int i = 0; i < 50; ++i) {
        const double mid = 0.5 * (lo + hi);
        (sampler.wsSample(sp.point + sp.normal * mid) > 0.5 ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}

inline SurfaceError measureSurfaceError(const openvdb::FloatGrid& density,
                                        const std::vector<SurfacePoint>& points) {
    const TrilinearSampler sampler(density);
    const double h = density.voxelSize()[0];
    SurfaceError e;
    double sum2 = 0, sumAngle = 0;
    for (const SurfacePoint& sp : points) {
        const double t = surfaceOffset(sampler, h, sp);
        const openvdb::Vec3d x = sp.point + sp.normal * t;
        openvdb::Vec3d g;
        for (int a = 0; a < 3; ++a) {
            openvdb::Vec3d step(0.0);
            step[a] = h;
            g[a] = sampler.wsSample(x - step) - sampler.wsSample(x + step);  // minus the gradient
        }
        const double cosAngle = std::clamp(g.unitSafe().dot(sp.normal), -1.0, 1.0);
        const double angle = std::acos(cosAngle) * 180.0 / M_PI;
        sum2 += (t / h) * (t / h);
        e.maxVoxels = std::max(e.maxVoxels, std::abs(t / h));
        sumAngle += angle;
        e.maxAngleDeg = std::max(e.maxAngleDeg, angle);
    }
    e.rmsVoxels = std::sqrt(sum2 / points.size());
    e.meanAngleDeg = sumAngle / points.size();
    return e;
}

inline openvdb::Vec3d randomDirection(std::mt19937& rng) {
    std::normal_distribution<double> n;
    return openvdb::Vec3d(n(rng), n(rng), n(rng)).unitSafe();
}

inline std::vector<SurfacePoint> spherePoints(double radius, int count, unsigned seed = 1) {
    std::mt19937 rng(seed);
    std::vector<SurfacePoint> pts;
    for (int i = 0; i < count; ++i) {
        const openvdb::Vec3d d = randomDirection(rng);
        pts.push_back({d * radius, d});
    }
    return pts;
}

/// Points on the faces of a box of the given full size, at least `margin` from every edge.
inline std::vector<SurfacePoint> boxPoints(const openvdb::Vec3d& size, double margin, int count,
                                           unsigned seed = 2) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    std::vector<SurfacePoint> pts;
    for (int i = 0; i < count; ++i) {
        const int axis = i % 3, sign = (i / 3) % 2 ? 1 : -1;
        openvdb::Vec3d p, n(0.0);
        for (int a = 0; a < 3; ++a) p[a] = u(rng) * (0.5 * size[a] - margin);
        p[axis] = sign * 0.5 * size[axis];
        n[axis] = sign;
        pts.push_back({p, n});
    }
    return pts;
}

/// Points on a cylinder along y: its side and its caps, at least `margin` from the rims.
inline std::vector<SurfacePoint> cylinderPoints(double radius, double height, double margin, int count,
                                                unsigned seed = 3) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::vector<SurfacePoint> pts;
    for (int i = 0; i < count; ++i) {
        const double theta = 2.0 * M_PI * u(rng);
        const openvdb::Vec3d radial(std::cos(theta), 0.0, std::sin(theta));
        if (i % 2 == 0) {
            const double y = (u(rng) - 0.5) * (height - 2.0 * margin);
            pts.push_back({radial * radius + openvdb::Vec3d(0, y, 0), radial});
        } else {
            const double rho = std::sqrt(u(rng)) * (radius - margin), sign = i % 4 == 1 ? 1.0 : -1.0;
            pts.push_back(
                {radial * rho + openvdb::Vec3d(0, sign * 0.5 * height, 0), openvdb::Vec3d(0, sign, 0)});
        }
    }
    return pts;
}

/// Points on a torus in the xz plane.
inline std::vector<SurfacePoint> torusPoints(double major, double minor, int count, unsigned seed = 4) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(0.0, 2.0 * M_PI);
    std::vector<SurfacePoint> pts;
    for (int i = 0; i < count; ++i) {
        const double theta = u(rng), phi = u(rng);
        const openvdb::Vec3d n(std::cos(phi) * std::cos(theta), std::sin(phi),
                               std::cos(phi) * std::sin(theta));
        const openvdb::Vec3d c(major * std::cos(theta), 0.0, major * std::sin(theta));
        pts.push_back({c + n * minor, n});
    }
    return pts;
}

}  // namespace volt::test
