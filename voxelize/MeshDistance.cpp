#include "voxelize/MeshDistance.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace volt {

using openvdb::Vec3d;

namespace {
constexpr int kLeafSize = 4;

double boxDistance2(const Vec3d& p, const openvdb::Vec3f& lo, const openvdb::Vec3f& hi) {
    double d2 = 0.0;
    for (int a = 0; a < 3; ++a) {
        const double v = p[a] < lo[a] ? lo[a] - p[a] : (p[a] > hi[a] ? p[a] - hi[a] : 0.0);
        d2 += v * v;
    }
    return d2;
}
}  // namespace

MeshDistance::MeshDistance(const std::vector<Vec3d>& positions, const std::vector<openvdb::Vec3I>& triangles) {
    std::vector<Corners> tris(triangles.size());
    for (std::size_t t = 0; t < triangles.size(); ++t)
        tris[t] = {positions[triangles[t][0]], positions[triangles[t][1]], positions[triangles[t][2]], t};
    nodes_.reserve(2 * tris.size() / kLeafSize + 2);
    if (!tris.empty()) build(0, static_cast<int>(tris.size()), tris);
    triangles_ = std::move(tris);
    slotOf_.resize(triangles_.size());
    for (std::size_t i = 0; i < triangles_.size(); ++i) slotOf_[triangles_[i].index] = static_cast<int>(i);
}

int MeshDistance::build(int first, int count, std::vector<Corners>& tris) {
    const int index = static_cast<int>(nodes_.size());
    nodes_.push_back({});
    Node node{openvdb::Vec3f(std::numeric_limits<float>::max()), openvdb::Vec3f(-std::numeric_limits<float>::max()),
              first, 0, -1, -1};
    Vec3d clo(1e300), chi(-1e300);
    for (int i = first; i < first + count; ++i) {
        for (const Vec3d* v : {&tris[i].a, &tris[i].b, &tris[i].c})
            for (int k = 0; k < 3; ++k) {
                // Round outwards so that the float box never excludes a point of the triangle.
                node.lo[k] = std::min(node.lo[k], std::nextafter(static_cast<float>((*v)[k]), -1e30f));
                node.hi[k] = std::max(node.hi[k], std::nextafter(static_cast<float>((*v)[k]), 1e30f));
            }
        const Vec3d c = (tris[i].a + tris[i].b + tris[i].c) / 3.0;
        for (int k = 0; k < 3; ++k) clo[k] = std::min(clo[k], c[k]), chi[k] = std::max(chi[k], c[k]);
    }
    if (count <= kLeafSize) {
        node.count = count;
        nodes_[index] = node;
        return index;
    }
    const Vec3d extent = chi - clo;
    const int axis = extent[0] > extent[1] ? (extent[0] > extent[2] ? 0 : 2) : (extent[1] > extent[2] ? 1 : 2);
    const int mid = first + count / 2;
    std::nth_element(tris.begin() + first, tris.begin() + mid, tris.begin() + first + count,
                     [axis](const Corners& x, const Corners& y) {
                         return x.a[axis] + x.b[axis] + x.c[axis] < y.a[axis] + y.b[axis] + y.c[axis];
                     });
    node.left = build(first, mid - first, tris);
    node.right = build(mid, first + count - mid, tris);
    nodes_[index] = node;
    return index;
}

// The closest point of triangle t to p, by the Voronoi regions of its vertices, edges and face;
// returns the squared distance.
double MeshDistance::toTriangle(const Vec3d& p, const Corners& t, Closest& out) {
    const Vec3d ab = t.b - t.a, ac = t.c - t.a, ap = p - t.a;
    const double d1 = ab.dot(ap), d2 = ac.dot(ap);
    double u, v, w;  // barycentric weights of a, b, c
    if (d1 <= 0.0 && d2 <= 0.0) {
        u = 1, v = 0, w = 0;
    } else {
        const Vec3d bp = p - t.b;
        const double d3 = ab.dot(bp), d4 = ac.dot(bp);
        const Vec3d cp = p - t.c;
        const double d5 = ab.dot(cp), d6 = ac.dot(cp);
        const double vc = d1 * d4 - d3 * d2, vb = d5 * d2 - d1 * d6, va = d3 * d6 - d5 * d4;
        if (d3 >= 0.0 && d4 <= d3) {
            u = 0, v = 1, w = 0;
        } else if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) {
            const double s = d1 / (d1 - d3);
            u = 1 - s, v = s, w = 0;
        } else if (d6 >= 0.0 && d5 <= d6) {
            u = 0, v = 0, w = 1;
        } else if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) {
            const double s = d2 / (d2 - d6);
            u = 1 - s, v = 0, w = s;
        } else if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) {
            const double s = (d4 - d3) / ((d4 - d3) + (d5 - d6));
            u = 0, v = 1 - s, w = s;
        } else {
            const double denom = 1.0 / (va + vb + vc);
            v = vb * denom, w = vc * denom, u = 1.0 - v - w;
        }
    }
    out.point = t.a * u + t.b * v + t.c * w;
    out.barycentric[0] = u, out.barycentric[1] = v, out.barycentric[2] = w;
    out.triangle = t.index;
    return (p - out.point).lengthSqr();
}

MeshDistance::Closest MeshDistance::closest(const Vec3d& p, const Closest* hint) const {
    Closest best, candidate;
    double best2 = std::numeric_limits<double>::infinity();
    if (hint && hint->triangle < slotOf_.size()) best2 = toTriangle(p, triangles_[slotOf_[hint->triangle]], best);
    int stack[128];
    int top = 0;
    if (!nodes_.empty()) stack[top++] = 0;
    while (top > 0) {
        const Node& node = nodes_[stack[--top]];
        if (boxDistance2(p, node.lo, node.hi) >= best2) continue;
        if (node.count > 0) {
            for (int i = node.first; i < node.first + node.count; ++i) {
                const double d2 = toTriangle(p, triangles_[i], candidate);
                if (d2 < best2) best2 = d2, best = candidate;
            }
            continue;
        }
        // Visit the nearer child first: push it last.
        const double dl = boxDistance2(p, nodes_[node.left].lo, nodes_[node.left].hi);
        const double dr = boxDistance2(p, nodes_[node.right].lo, nodes_[node.right].hi);
        if (dl < dr) {
            if (dr < best2) stack[top++] = node.right;
            stack[top++] = node.left;
        } else {
            if (dl < best2) stack[top++] = node.left;
            stack[top++] = node.right;
        }
    }
    best.distance = std::sqrt(best2);
    return best;
}

}  // namespace volt
