#include "mesh/MeshDistance.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_invoke.h>

namespace volt {

using openvdb::Vec3d;

namespace {
constexpr int kLeafSize = TrianglePacket::kLanes;

double boxDistance2(const Vec3d& p, const openvdb::Vec3f& lo, const openvdb::Vec3f& hi) {
    double d2 = 0.0;
    for (int a = 0; a < 3; ++a) {
        const double v = p[a] < lo[a] ? lo[a] - p[a] : (p[a] > hi[a] ? p[a] - hi[a] : 0.0);
        d2 += v * v;
    }
    return d2;
}
}  // namespace

MeshDistance::MeshDistance(const std::vector<Vec3d>& positions,
                           const std::vector<openvdb::Vec3I>& triangles) {
    const std::size_t n = triangles.size();
    std::vector<Corners> tris(n);
    std::vector<Item> items(n);
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n), [&](const tbb::blocked_range<std::size_t>& r) {
        for (std::size_t t = r.begin(); t != r.end(); ++t) {
            tris[t] = {positions[triangles[t][0]], positions[triangles[t][1]], positions[triangles[t][2]], t};
            Item& item = items[t];
            item.triangle = static_cast<int>(t);
            item.lo = openvdb::Vec3f(std::numeric_limits<float>::max());
            item.hi = openvdb::Vec3f(-std::numeric_limits<float>::max());
            for (const Vec3d* v : {&tris[t].a, &tris[t].b, &tris[t].c})
                for (int k = 0; k < 3; ++k) {
                    // Round outwards so that the float box never excludes a point of the triangle.
                    item.lo[k] = std::min(item.lo[k], std::nextafter(static_cast<float>((*v)[k]), -1e30f));
                    item.hi[k] = std::max(item.hi[k], std::nextafter(static_cast<float>((*v)[k]), 1e30f));
                }
            item.centroid = openvdb::Vec3f((tris[t].a + tris[t].b + tris[t].c) / 3.0);
        }
    });
    if (n > 0) {
        nodes_.resize(nodeCount(static_cast<int>(n)));
        build(0, 0, static_cast<int>(n), items);
    }
    triangles_.resize(n);
    slotOf_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        triangles_[i] = tris[items[i].triangle];
        slotOf_[items[i].triangle] = static_cast<int>(i);
    }
    leafOf_.resize(n);
    for (std::size_t i = 0; i < nodes_.size(); ++i)
        if (nodes_[i].count > 0)
            for (int t = nodes_[i].first; t < nodes_[i].first + nodes_[i].count; ++t) leafOf_[t] = int(i);
    // A leaf's `left` is its packet.
    packets_.reserve((n + kLeafSize - 1) / kLeafSize);
    for (Node& node : nodes_) {
        if (node.count == 0) continue;
        node.left = static_cast<int>(packets_.size());
        TrianglePacket& k = packets_.emplace_back();
        k.anchor = triangles_[node.first].a;
        for (int j = 0; j < kLeafSize; ++j) {
            const Corners& t = triangles_[node.first + std::min(j, node.count - 1)];
            k.set(j, t.a, t.b, t.c);
        }
    }
}

// Median splits make the tree's shape a function of the count alone, so every subtree's place
// in nodes_ is known up front and the halves can be built in parallel. The left half takes a
// whole number of leaves, so that every leaf but the last fills its packet.
int MeshDistance::leftCount(int count) {
    const int leaves = (count + kLeafSize - 1) / kLeafSize;
    return (leaves + 1) / 2 * kLeafSize;
}

int MeshDistance::nodeCount(int count) {
    return count <= kLeafSize ? 1 : 1 + nodeCount(leftCount(count)) + nodeCount(count - leftCount(count));
}

void MeshDistance::build(int index, int first, int count, std::vector<Item>& items) {
    Node& node = nodes_[index];
    node.lo = openvdb::Vec3f(std::numeric_limits<float>::max());
    node.hi = openvdb::Vec3f(-std::numeric_limits<float>::max());
    openvdb::Vec3f clo(std::numeric_limits<float>::max()), chi(-std::numeric_limits<float>::max());
    for (int i = first; i < first + count; ++i) {
        node.lo = openvdb::math::minComponent(node.lo, items[i].lo);
        node.hi = openvdb::math::maxComponent(node.hi, items[i].hi);
        clo = openvdb::math::minComponent(clo, items[i].centroid);
        chi = openvdb::math::maxComponent(chi, items[i].centroid);
    }
    node.first = first;
    node.count = 0;
    if (count <= kLeafSize) {
        node.count = count;
        return;
    }
    const openvdb::Vec3f extent = chi - clo;
    const int axis =
        extent[0] > extent[1] ? (extent[0] > extent[2] ? 0 : 2) : (extent[1] > extent[2] ? 1 : 2);
    const int half = leftCount(count);
    std::nth_element(items.begin() + first, items.begin() + first + half, items.begin() + first + count,
                     [axis](const Item& x, const Item& y) { return x.centroid[axis] < y.centroid[axis]; });
    node.left = index + 1;
    node.right = index + 1 + nodeCount(half);
    auto left = [&] { build(node.left, first, half, items); };
    auto right = [&] { build(node.right, first + half, count - half, items); };
    if (count > 8192) {
        tbb::parallel_invoke(left, right);
    } else {
        left();
        right();
    }
}

template <typename F>
void MeshDistance::eachLeafMeeting(const openvdb::BBoxd& box, F f) const {
    int stack[128];
    int top = 0;
    if (!nodes_.empty()) stack[top++] = 0;
    while (top > 0) {
        const Node& node = nodes_[stack[--top]];
        bool apart = false;
        for (int a = 0; a < 3; ++a) apart |= node.lo[a] > box.max()[a] || node.hi[a] < box.min()[a];
        if (apart) continue;
        if (node.count > 0) {
            f(node);
            continue;
        }
        stack[top++] = node.left;
        stack[top++] = node.right;
    }
}

void MeshDistance::overlapping(const openvdb::BBoxd& box, std::vector<std::size_t>& out) const {
    out.clear();
    eachLeafMeeting(box, [&](const Node& leaf) {
        for (int i = leaf.first; i < leaf.first + leaf.count; ++i) out.push_back(triangles_[i].index);
    });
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

void MeshDistance::near(const Vec3d& center, double reach, NearSet& out) const {
    out.center_ = center;
    out.leaves_.clear();
    const double reach2 = reach * reach;
    int stack[128];
    int top = 0;
    if (!nodes_.empty()) stack[top++] = 0;
    while (top > 0) {
        const Node& node = nodes_[stack[--top]];
        const double d2 = boxDistance2(center, node.lo, node.hi);
        if (d2 >= reach2) continue;
        if (node.count > 0) {
            out.leaves_.push_back({std::sqrt(d2), node.lo, node.hi, node.first, node.count, node.left});
            continue;
        }
        stack[top++] = node.left;
        stack[top++] = node.right;
    }
    std::sort(out.leaves_.begin(), out.leaves_.end(),
              [](const NearSet::Leaf& x, const NearSet::Leaf& y) { return x.distance < y.distance; });
    // The triangles themselves within the reach, nearest first, packed anew: closestAmong()
    // stops at the first packet too far for its best so far. (A leaf's box spans all its
    // triangles; on CAD strips most of a box's triangles are out of reach.) Distances in float
    // are rounded down by far more than their error.
    out.candidates_.clear();
    const float slack = 1e-5f * float(reach);
    for (const NearSet::Leaf& leaf : out.leaves_) {
        float d2[TrianglePacket::kLanes];
        packets_[leaf.packet].distance2(center, d2);
        for (int j = 0; j < leaf.count; ++j) {
            const float d = std::sqrt(d2[j]) * (1.0f - 1e-5f) - slack;
            if (d < reach) out.candidates_.push_back({std::max(d, 0.0f), leaf.first + j});
        }
    }
    std::sort(
        out.candidates_.begin(), out.candidates_.end(),
        [](const NearSet::Candidate& x, const NearSet::Candidate& y) { return x.distance < y.distance; });
    constexpr int kLanes = TrianglePacket::kLanes;
    out.packets_.resize((out.candidates_.size() + kLanes - 1) / kLanes);
    for (std::size_t g = 0; g < out.packets_.size(); ++g) {
        TrianglePacket& k = out.packets_[g];
        k.anchor = center;
        for (int j = 0; j < kLanes; ++j) {
            const int slot = out.candidates_[std::min(g * kLanes + j, out.candidates_.size() - 1)].slot;
            const TrianglePacket& from = packets_[nodes_[leafOf_[slot]].left];
            k.copy(j, from, slot - nodes_[leafOf_[slot]].first);
        }
    }
}

VOLT_AVX2_CLONES MeshDistance::Closest MeshDistance::closestAmong(const Vec3d& p, const NearSet& near,
                                                                  double cap) const {
    // A triangle at distance e from the center is at least e - |p - center| from p.
    const double offset = (p - near.center_).length();
    double best = cap, best2 = cap * cap;
    int winner = -1;
    constexpr int kLanes = TrianglePacket::kLanes;
    const std::size_t n = near.candidates_.size();
    for (std::size_t g = 0; g < near.packets_.size(); ++g) {
        if (near.candidates_[g * kLanes].distance - offset >= best) break;
        float d2[kLanes];
        near.packets_[g].distance2(p, d2);
        const int count = int(std::min<std::size_t>(kLanes, n - g * kLanes));
        for (int j = 0; j < count; ++j)
            if (d2[j] < best2)
                best2 = d2[j], best = std::sqrt(best2), winner = near.candidates_[g * kLanes + j].slot;
    }
    Closest c;
    if (winner < 0) {
        c.distance = cap;
        return c;
    }
    c.distance = std::sqrt(toTriangle(p, triangles_[winner], c));
    return c;
}

void MeshDistance::facesIn(const NearSet& near, const openvdb::BBoxd& box, FaceSet& out) const {
    out.faces_.clear();
    // Leaves come nearest first: none beyond the box's farthest corner from the set's center.
    const Vec3d far = openvdb::math::maxComponent(box.max() - near.center_, near.center_ - box.min());
    const double reach = far.length(), diagonal = box.extents().length();
    auto apart = [&](const Vec3d& lo, const Vec3d& hi) {
        bool out = false;
        for (int a = 0; a < 3; ++a) out |= lo[a] > box.max()[a] || hi[a] < box.min()[a];
        return out;
    };
    for (const NearSet::Leaf& leaf : near.leaves_) {
        if (leaf.distance > reach) break;
        if (apart(leaf.lo, leaf.hi)) continue;
        for (int i = leaf.first; i < leaf.first + leaf.count; ++i) addFace(triangles_[i], box, diagonal, out);
    }
}

void MeshDistance::addFace(const Corners& t, const openvdb::BBoxd& box, double diagonal, FaceSet& out) {
    const Vec3d lo = openvdb::math::minComponent(t.a, openvdb::math::minComponent(t.b, t.c));
    const Vec3d hi = openvdb::math::maxComponent(t.a, openvdb::math::maxComponent(t.b, t.c));
    for (int a = 0; a < 3; ++a)
        if (lo[a] > box.max()[a] || hi[a] < box.min()[a]) return;
    // Tolerances far above double rounding, relative to the size of any configuration of the
    // triangle and a segment in the box.
    const Vec3d n = (t.b - t.a).cross(t.c - t.a);
    const double scale =
        (t.a - box.getCenter()).length() + diagonal + (t.b - t.a).length() + (t.c - t.a).length();
    out.faces_.push_back({t.a, t.b, t.c, n, 1e-9 * scale * n.length(), 1e-9 * scale * scale});
}

void MeshDistance::facesAlong(const Vec3d& from, const Vec3d& to, FaceSet& out) const {
    out.faces_.clear();
    const openvdb::BBoxd box(openvdb::math::minComponent(from, to), openvdb::math::maxComponent(from, to));
    const double diagonal = box.extents().length();
    eachLeafMeeting(box, [&](const Node& leaf) {
        for (int i = leaf.first; i < leaf.first + leaf.count; ++i) addFace(triangles_[i], box, diagonal, out);
    });
}

std::optional<int> MeshDistance::crossings(const Vec3d& from, const Vec3d& to, const FaceSet& faces) const {
    const Vec3d d = to - from;
    const double length = d.length();
    int sum = 0;
    for (const FaceSet::Face& t : faces.faces_) {
        const double s0 = (from - t.a).dot(t.n), s1 = (to - t.a).dot(t.n);
        if ((s0 > t.tolPlane && s1 > t.tolPlane) || (s0 < -t.tolPlane && s1 < -t.tolPlane)) continue;
        // The segment's line passes through the triangle when it turns the same way around
        // each of the three edges.
        const Vec3d pa = t.a - from, pb = t.b - from, pc = t.c - from;
        const double w[3] = {d.dot(pa.cross(pb)), d.dot(pb.cross(pc)), d.dot(pc.cross(pa))};
        const double tolEdge = length * t.scale2;
        bool positive = false, negative = false, touching = false;
        for (double v : w)
            positive |= v > tolEdge, negative |= v < -tolEdge, touching |= std::abs(v) <= tolEdge;
        if (positive && negative) continue;  // the line misses the triangle
        if (touching || std::abs(s0) <= t.tolPlane || std::abs(s1) <= t.tolPlane) return std::nullopt;
        sum += s0 > 0.0 ? 1 : -1;  // from the front (the normal's side) to the back: entering
    }
    return sum;
}

VOLT_AVX2_CLONES MeshDistance::Closest MeshDistance::closest(const Vec3d& p, const Closest* hint) const {
    double best2 = std::numeric_limits<double>::infinity();
    int winner = -1;
    if (hint && hint->triangle < slotOf_.size()) {
        Closest h;
        winner = slotOf_[hint->triangle];
        best2 = toTriangle(p, triangles_[winner], h);
    }
    int stack[128];
    int top = 0;
    if (!nodes_.empty()) stack[top++] = 0;
    while (top > 0) {
        const Node& node = nodes_[stack[--top]];
        if (boxDistance2(p, node.lo, node.hi) >= best2) continue;
        if (node.count > 0) {
            float d2[TrianglePacket::kLanes];
            packets_[node.left].distance2(p, d2);
            for (int j = 0; j < node.count; ++j)
                if (d2[j] < best2) best2 = d2[j], winner = node.first + j;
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
    Closest c;
    if (winner >= 0) c.distance = std::sqrt(toTriangle(p, triangles_[winner], c));
    return c;
}

}  // namespace volt
