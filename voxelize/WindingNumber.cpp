#include "voxelize/WindingNumber.h"

#include <algorithm>
#include <cmath>

#include <tbb/parallel_invoke.h>

namespace volt {

using openvdb::Vec3d;

namespace {

constexpr int kLeafSize = 8;

// The signed solid angle of triangle (a, b, c) seen from the origin (Van Oosterom and
// Strackee 1983): positive when the triangle winds counter-clockwise seen from the origin's
// side opposite its normal, i.e. when the origin is behind it.
double solidAngle(const Vec3d& a, const Vec3d& b, const Vec3d& c) {
    const double la = a.length(), lb = b.length(), lc = c.length();
    const double det = a.dot(b.cross(c));
    const double div = la * lb * lc + a.dot(b) * lc + a.dot(c) * lb + b.dot(c) * la;
    return 2.0 * std::atan2(det, div);
}

}  // namespace

WindingNumber::WindingNumber(const std::vector<Vec3d>& positions, const std::vector<openvdb::Vec3I>& triangles,
                             double maxEdge) {
    // Solid angles add up over the pieces of a triangle, so long triangles (a CAD cylinder's
    // strips) are split into pieces no longer than maxEdge: clusters stay compact, and a query
    // beside a long triangle opens only the pieces near it.
    std::vector<Corners> corners;
    corners.reserve(triangles.size());
    std::vector<Corners> pending;
    const double max2 = maxEdge * maxEdge;
    for (const openvdb::Vec3I& t : triangles) {
        pending.push_back({positions[t[0]], positions[t[1]], positions[t[2]]});
        while (!pending.empty()) {
            const Corners c = pending.back();
            pending.pop_back();
            const double ab = (c.b - c.a).lengthSqr(), bc = (c.c - c.b).lengthSqr(), ca = (c.a - c.c).lengthSqr();
            if (std::max({ab, bc, ca}) <= max2) {
                corners.push_back(c);
            } else if (ab >= bc && ab >= ca) {
                const Vec3d m = (c.a + c.b) * 0.5;
                pending.push_back({c.a, m, c.c}), pending.push_back({m, c.b, c.c});
            } else if (bc >= ca) {
                const Vec3d m = (c.b + c.c) * 0.5;
                pending.push_back({c.a, c.b, m}), pending.push_back({c.a, m, c.c});
            } else {
                const Vec3d m = (c.c + c.a) * 0.5;
                pending.push_back({c.a, c.b, m}), pending.push_back({m, c.b, c.c});
            }
        }
    }
    const int n = static_cast<int>(corners.size());
    std::vector<Vec3d> centroids(n), areas(n);
    std::vector<int> order(n);
    for (int t = 0; t < n; ++t) {
        centroids[t] = (corners[t].a + corners[t].b + corners[t].c) / 3.0;
        areas[t] = 0.5 * (corners[t].b - corners[t].a).cross(corners[t].c - corners[t].a);
        order[t] = t;
    }
    if (n > 0) {
        nodes_.resize(nodeCount(n));
        build(0, 0, n, order, centroids, areas, corners);
    }
    triangles_.resize(n);
    for (int i = 0; i < n; ++i) triangles_[i] = corners[order[i]];
}

// Splits at the median make the tree's shape a function of the count alone: every subtree's
// place in nodes_ is known up front, and large halves are built in parallel.
int WindingNumber::nodeCount(int count) {
    return count <= kLeafSize ? 1 : 1 + nodeCount(count / 2) + nodeCount(count - count / 2);
}

void WindingNumber::build(int index, int first, int count, std::vector<int>& order, const std::vector<Vec3d>& centroids,
                          const std::vector<Vec3d>& areas, const std::vector<Corners>& corners) {
    Vec3d dipole(0.0), weighted(0.0), lo(1e300), hi(-1e300);
    double area = 0.0;
    for (int i = first; i < first + count; ++i) {
        const int t = order[i];
        dipole += areas[t];
        const double a = areas[t].length();
        weighted += centroids[t] * a;
        area += a;
        for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], centroids[t][k]), hi[k] = std::max(hi[k], centroids[t][k]);
    }
    const Vec3d center = area > 0.0 ? weighted / area : (lo + hi) * 0.5;
    double radius = 0.0;
    // The second moment sum_t area_t n_t (x) (centroid_t - center), for the expansion's next term.
    openvdb::Mat3d moment(openvdb::Mat3d::zero());
    for (int i = first; i < first + count; ++i) {
        const int t = order[i];
        const Corners& c = corners[t];
        radius = std::max({radius, (c.a - center).length(), (c.b - center).length(), (c.c - center).length()});
        const Vec3d d = centroids[t] - center;
        for (int r = 0; r < 3; ++r)
            for (int k = 0; k < 3; ++k) moment(r, k) += areas[t][r] * d[k];
    }
    Node& node = nodes_[index];
    node = Node{center, dipole, moment, radius * radius, first, 0, -1, -1};
    if (count <= kLeafSize) {
        node.count = count;
        return;
    }
    const Vec3d extent = hi - lo;
    const int axis = extent[0] > extent[1] ? (extent[0] > extent[2] ? 0 : 2) : (extent[1] > extent[2] ? 1 : 2);
    const int half = count / 2;
    std::nth_element(order.begin() + first, order.begin() + first + half, order.begin() + first + count,
                     [&](int a, int b) { return centroids[a][axis] < centroids[b][axis]; });
    node.left = index + 1;
    node.right = index + 1 + nodeCount(half);
    auto left = [&, l = node.left] { build(l, first, half, order, centroids, areas, corners); };
    auto right = [&, r = node.right] { build(r, first + half, count - half, order, centroids, areas, corners); };
    if (count > 8192) tbb::parallel_invoke(left, right);
    else left(), right();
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
