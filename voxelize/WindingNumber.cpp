#include "voxelize/WindingNumber.h"

#include <algorithm>
#include <cmath>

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
                             double beta)
    : beta_(beta) {
    const int n = static_cast<int>(triangles.size());
    std::vector<Corners> corners(n);
    std::vector<Vec3d> centroids(n), areas(n);
    std::vector<int> order(n);
    for (int t = 0; t < n; ++t) {
        corners[t] = {positions[triangles[t][0]], positions[triangles[t][1]], positions[triangles[t][2]]};
        centroids[t] = (corners[t].a + corners[t].b + corners[t].c) / 3.0;
        areas[t] = 0.5 * (corners[t].b - corners[t].a).cross(corners[t].c - corners[t].a);
        order[t] = t;
    }
    nodes_.reserve(2 * n / kLeafSize + 2);
    if (n > 0) build(0, n, order, centroids, areas, corners);
    triangles_.resize(n);
    for (int i = 0; i < n; ++i) triangles_[i] = corners[order[i]];
}

int WindingNumber::build(int first, int count, std::vector<int>& order, const std::vector<Vec3d>& centroids,
                         const std::vector<Vec3d>& areas, const std::vector<Corners>& corners) {
    const int index = static_cast<int>(nodes_.size());
    nodes_.push_back({});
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
    Vec3d center = area > 0.0 ? weighted / area : (lo + hi) * 0.5;
    double radius = 0.0;
    for (int i = first; i < first + count; ++i) {
        const Corners& c = corners[order[i]];
        radius = std::max({radius, (c.a - center).length(), (c.b - center).length(), (c.c - center).length()});
    }
    Node node{center, dipole, beta_ * beta_ * radius * radius, first, 0, -1, -1};
    if (count <= kLeafSize) {
        node.count = count;
        nodes_[index] = node;
        return index;
    }
    const Vec3d extent = hi - lo;
    const int axis = extent[0] > extent[1] ? (extent[0] > extent[2] ? 0 : 2) : (extent[1] > extent[2] ? 1 : 2);
    const int mid = first + count / 2;
    std::nth_element(order.begin() + first, order.begin() + mid, order.begin() + first + count,
                     [&](int a, int b) { return centroids[a][axis] < centroids[b][axis]; });
    node.left = build(first, mid - first, order, centroids, areas, corners);
    node.right = build(mid, first + count - mid, order, centroids, areas, corners);
    nodes_[index] = node;
    return index;
}

double WindingNumber::operator()(const Vec3d& p) const {
    if (nodes_.empty()) return 0.0;
    double omega = 0.0;
    int stack[128];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
        const Node& node = nodes_[stack[--top]];
        const Vec3d r = node.center - p;
        const double r2 = r.dot(r);
        if (r2 > node.radius2) {
            omega += node.dipole.dot(r) / (r2 * std::sqrt(r2));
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
