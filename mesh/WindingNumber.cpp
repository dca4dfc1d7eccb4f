#include "mesh/WindingNumber.h"

#include <algorithm>
#include <cmath>

#include <tbb/parallel_for.h>
#include <tbb/parallel_invoke.h>

namespace volt {

using openvdb::Vec3d;

namespace {

constexpr int kLeafSize = 8;

// atan2 within 1e-10, several times faster than libm's, for the near field's solid angles (on
// an IFC house they took 43% of a voxelization in libm): reduced to |t| <= tan(pi / 8), where
// the odd series to t^21 converges.
double atan2Fast(double y, double x) {
    const double ax = std::abs(x), ay = std::abs(y);
    const double hi = std::max(ax, ay), lo = std::min(ax, ay);
    if (hi == 0.0) return 0.0;
    double a = lo / hi, base = 0.0;
    if (a > 0.41421356237309503) a = (a - 1.0) / (a + 1.0), base = M_PI / 4.0;
    const double t2 = a * a;
    double series = 1.0 / 21.0;
    for (int k = 19; k >= 1; k -= 2) series = 1.0 / k - t2 * series;
    double r = base + a * series;
    if (ay > ax) r = M_PI / 2.0 - r;
    if (x < 0.0) r = M_PI - r;
    return y < 0.0 ? -r : r;
}

// The signed solid angle of triangle (a, b, c) seen from the origin (Van Oosterom and
// Strackee 1983): positive when the triangle winds counter-clockwise seen from the origin's
// side opposite its normal, i.e. when the origin is behind it.
double solidAngle(const Vec3d& a, const Vec3d& b, const Vec3d& c) {
    const double la = a.length(), lb = b.length(), lc = c.length();
    const double det = a.dot(b.cross(c));
    const double div = la * lb * lc + a.dot(b) * lc + a.dot(c) * lb + b.dot(c) * la;
    return 2.0 * atan2Fast(det, div);
}

}  // namespace

namespace {

// Splits a triangle into pieces no longer than maxEdge (halving the longest edge), in order.
template <typename Emit>
void split(const Vec3d& a, const Vec3d& b, const Vec3d& c, double max2, Emit&& out) {
    const double ab = (b - a).lengthSqr(), bc = (c - b).lengthSqr(), ca = (a - c).lengthSqr();
    if (std::max({ab, bc, ca}) <= max2) {
        out(a, b, c);
    } else if (ab >= bc && ab >= ca) {
        const Vec3d m = (a + b) * 0.5;
        split(a, m, c, max2, out), split(m, b, c, max2, out);
    } else if (bc >= ca) {
        const Vec3d m = (b + c) * 0.5;
        split(a, b, m, max2, out), split(a, m, c, max2, out);
    } else {
        const Vec3d m = (c + a) * 0.5;
        split(a, b, m, max2, out), split(m, b, c, max2, out);
    }
}

}  // namespace

WindingNumber::WindingNumber(const std::vector<Vec3d>& positions,
                             const std::vector<openvdb::Vec3I>& triangles, double maxEdge) {
    // Solid angles add up over the pieces of a triangle, so long triangles (a CAD cylinder's
    // strips) are split into pieces no longer than maxEdge: clusters stay compact, and a query
    // beside a long triangle opens only the pieces near it. Counted, then written in place, in
    // fixed blocks, so that the pieces' order - and the tree - do not depend on the threads.
    constexpr std::size_t kBlock = 4096;
    const std::size_t blocks = (triangles.size() + kBlock - 1) / kBlock;
    const double max2 = maxEdge * maxEdge;
    auto eachBlock = [&](auto f) {
        tbb::parallel_for(std::size_t(0), blocks, [&](std::size_t b) {
            for (std::size_t t = b * kBlock; t < std::min(triangles.size(), (b + 1) * kBlock); ++t)
                f(b, positions[triangles[t][0]], positions[triangles[t][1]], positions[triangles[t][2]]);
        });
    };
    std::vector<std::size_t> offset(blocks + 1, 0);
    eachBlock([&](std::size_t b, const Vec3d& p, const Vec3d& q, const Vec3d& r) {
        split(p, q, r, max2, [&](const Vec3d&, const Vec3d&, const Vec3d&) { ++offset[b + 1]; });
    });
    for (std::size_t b = 0; b < blocks; ++b) offset[b + 1] += offset[b];
    triangles_.resize(offset[blocks]);
    eachBlock([&](std::size_t b, const Vec3d& p, const Vec3d& q, const Vec3d& r) {
        split(p, q, r, max2, [&](const Vec3d& x, const Vec3d& y, const Vec3d& z) {
            triangles_[offset[b]++] = {x, y, z};
        });
    });
    if (!triangles_.empty()) {
        nodes_.resize(nodeCount(int(triangles_.size())));
        build(0, 0, int(triangles_.size()));
    }
}

// Splits at the median make the tree's shape a function of the count alone: every subtree's
// place in nodes_ is known up front, and large halves are built in parallel.
int WindingNumber::nodeCount(int count) {
    return count <= kLeafSize ? 1 : 1 + nodeCount(count / 2) + nodeCount(count - count / 2);
}

void WindingNumber::build(int index, int first, int count) {
    const auto begin = triangles_.begin() + first, end = begin + count;
    Vec3d dipole(0.0), weighted(0.0), lo(1e300), hi(-1e300);
    double area = 0.0;
    for (auto it = begin; it != end; ++it) {
        const Vec3d a = it->area(), centroid = it->centroid();
        dipole += a;
        weighted += centroid * a.length();
        area += a.length();
        lo = openvdb::math::minComponent(lo, centroid), hi = openvdb::math::maxComponent(hi, centroid);
    }
    const Vec3d center = area > 0.0 ? weighted / area : (lo + hi) * 0.5;
    double radius = 0.0;
    // The second moment sum_t area_t n_t (x) (centroid_t - center), for the expansion's next term.
    openvdb::Mat3d moment(openvdb::Mat3d::zero());
    for (auto it = begin; it != end; ++it) {
        radius = std::max(
            {radius, (it->a - center).length(), (it->b - center).length(), (it->c - center).length()});
        const Vec3d a = it->area(), d = it->centroid() - center;
        for (int r = 0; r < 3; ++r)
            for (int k = 0; k < 3; ++k) moment(r, k) += a[r] * d[k];
    }
    Node& node = nodes_[index];
    node = Node{center, dipole, moment, radius * radius, first, 0, -1, -1};
    if (count <= kLeafSize) {
        node.count = count;
        return;
    }
    const Vec3d extent = hi - lo;
    const int axis =
        extent[0] > extent[1] ? (extent[0] > extent[2] ? 0 : 2) : (extent[1] > extent[2] ? 1 : 2);
    const int half = count / 2;
    std::nth_element(begin, begin + half, end, [axis](const Corners& x, const Corners& y) {
        return x.a[axis] + x.b[axis] + x.c[axis] < y.a[axis] + y.b[axis] + y.c[axis];
    });
    node.left = index + 1;
    node.right = index + 1 + nodeCount(half);
    auto left = [&, l = node.left] { build(l, first, half); };
    auto right = [&, r = node.right] { build(r, first + half, count - half); };
    if (count > 8192)
        tbb::parallel_invoke(left, right);
    else
        left(), right();
}

double WindingNumber::share(const Vec3d& p, const Vec3d& a, const Vec3d& b, const Vec3d& c) {
    return solidAngle(a - p, b - p, c - p) / (4.0 * M_PI);
}

bool WindingNumber::inside(const Vec3d& p) const {
    const double coarse = (*this)(p, kCoarseBeta);
    if (std::abs(coarse - 0.5) > kCoarseMargin) return coarse > 0.5;
    return (*this)(p) > 0.5;
}

double WindingNumber::operator()(const Vec3d& p, double beta) const {
    if (nodes_.empty()) return 0.0;
    const double beta2 = beta * beta;
    double omega = 0.0;
    int stack[128];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
        const Node& node = nodes_[stack[--top]];
        const Vec3d r = node.center - p;
        const double r2 = r.dot(r);
        if (r2 > beta2 * node.radius2) {
            // The far field of the cluster's faces, to second order (Barill et al. 2018):
            // G(R + d) ~ G(R) + grad G(R) d with G(y) = y / |y|^3.
            const double inv3 = 1.0 / (r2 * std::sqrt(r2)), inv5 = inv3 / r2;
            const Vec3d mr = node.moment * r;
            const double trace = node.moment(0, 0) + node.moment(1, 1) + node.moment(2, 2);
            omega += node.dipole.dot(r) * inv3 + trace * inv3 - 3.0 * r.dot(mr) * inv5;
        } else if (node.count > 0) {
            for (int i = node.first; i < node.first + node.count; ++i) {
                const Corners& c = triangles_[i];
                omega += solidAngle(c.a - p, c.b - p, c.c - p);
            }
        } else {
            stack[top++] = node.left;
            stack[top++] = node.right;
        }
    }
    return omega / (4.0 * M_PI);
}

}  // namespace volt
