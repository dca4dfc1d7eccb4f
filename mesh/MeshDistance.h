#pragma once
// Exact closest points on a triangle mesh: a bounding volume hierarchy over the triangles,
// searched nearest-first from an upper bound. Callers that query nearby points one after
// another pass the previous answer's triangle as a hint: its distance bounds the search from the
// start, which prunes nearly the whole tree. (CGAL's AABB tree took 3.3 us a query on the
// benchmark mesh; this takes a fraction of that with hints.)
//
//   volt::MeshDistance dist(positions, triangles);
//   auto c = dist.closest(p);        // c.point, c.triangle, c.distance, c.barycentric
//   auto d = dist.closest(q, &c);    // q near p
//
// Points that come in clusters (the voxels of a small cell) share one search instead:
//
//   MeshDistance::NearSet near;
//   dist.near(center, reach, near);                 // every triangle closer than reach to center
//   auto e = dist.closestAmong(q, near, cap);       // exact if closer than cap, else distance cap
//   MeshDistance::FaceSet faces;
//   dist.facesIn(near, cellBox, faces);              // the triangles meeting a box around them
//   auto k = dist.crossings(center, q, faces);      // the winding number's jump from center to q

#include "mesh/TrianglePacket.h"

#include <openvdb/Types.h>
#include <openvdb/math/BBox.h>

#include <optional>
#include <vector>

namespace volt {

class MeshDistance {
public:
    MeshDistance(const std::vector<openvdb::Vec3d>& positions, const std::vector<openvdb::Vec3I>& triangles);

    struct Closest {
        openvdb::Vec3d point;
        std::size_t triangle = 0;
        double distance = 0.0;
        double barycentric[3] = {1.0, 0.0, 0.0};  ///< of point in its triangle
    };
    /// Safe to call from many threads at once.
    Closest closest(const openvdb::Vec3d& p, const Closest* hint = nullptr) const;

    /// The triangles that may be closer than some reach to a center, for closestAmong(). Reused
    /// from cell to cell (its storage stays allocated).
    class NearSet {
        friend class MeshDistance;
        struct Leaf {
            double distance;        ///< of its box from center_
            openvdb::Vec3f lo, hi;  ///< copied, to be read in order
            int first, count, packet;
        };
        struct Candidate {
            float distance;  ///< from center_, rounded down
            int slot;        ///< in triangles_
        };
        openvdb::Vec3d center_;
        std::vector<Leaf> leaves_;             ///< nearest first
        std::vector<Candidate> candidates_;    ///< the triangles within the reach, nearest first
        std::vector<TrianglePacket> packets_;  ///< the candidates, kLanes a packet, in order
    };
    /// Fills `out` with every triangle that may be closer than `reach` to `center`.
    void near(const openvdb::Vec3d& center, double reach, NearSet& out) const;
    /// The closest of the `near` triangles to p if it is closer than `cap`; otherwise a Closest
    /// with distance `cap` and nothing else set. Exact whenever every triangle closer than cap to
    /// p is among them: near(center, reach) holds all within reach - |p - center| of p.
    Closest closestAmong(const openvdb::Vec3d& p, const NearSet& near, double cap) const;

    /// The triangles of `near` whose bounding boxes meet `box`, for crossings() of segments
    /// inside it. Reused like a NearSet.
    class FaceSet {
        friend class MeshDistance;
        struct Face {
            openvdb::Vec3d a, b, c, n;  ///< corners, and the normal (b - a) x (c - a)
            double tolPlane, scale2;    ///< rounding tolerances for segments inside the box
        };
        std::vector<Face> faces_;
    };
    void facesIn(const NearSet& near, const openvdb::BBoxd& box, FaceSet& out) const;
    /// The triangles whose bounding boxes meet the segment's box, from the whole tree.
    void facesAlong(const openvdb::Vec3d& from, const openvdb::Vec3d& to, FaceSet& out) const;
    /// The sum of the jumps of the winding number along the segment from -> to: +1 for each
    /// triangle it passes from front to back, -1 back to front; `faces` must hold every triangle
    /// meeting the segment (facesIn() a box around it, of a NearSet reaching that far). Empty
    /// where the segment touches a triangle's edge, or an end lies on a triangle, too closely
    /// to decide in floating point.
    std::optional<int> crossings(const openvdb::Vec3d& from, const openvdb::Vec3d& to,
                                 const FaceSet& faces) const;
    /// Whether f(t) holds for some triangle t of `near` (t: the caller's triangle index).
    template <typename F>
    bool anyOf(const NearSet& near, F f) const {
        for (const NearSet::Leaf& leaf : near.leaves_)
            for (int i = leaf.first; i < leaf.first + leaf.count; ++i)
                if (f(triangles_[i].index)) return true;
        return false;
    }

    /// Calls f(k, a, b, c) with the corners of the k-th nearest triangle to `near`'s center, in
    /// order, for every one that may be closer than `reach` to it (reach within near()'s).
    template <typename F>
    void eachNearest(const NearSet& near, double reach, F f) const {
        for (std::size_t k = 0; k < near.candidates_.size() && near.candidates_[k].distance < reach; ++k) {
            const Corners& t = triangles_[std::size_t(near.candidates_[k].slot)];
            f(k, t.a, t.b, t.c);
        }
    }

    /// Appends to `out` (after clearing it) every triangle whose bounding box may overlap `box`.
    void overlapping(const openvdb::BBoxd& box, std::vector<std::size_t>& out) const;

private:
    struct Node {
        openvdb::Vec3f lo, hi;
        int first, count;  ///< a leaf's triangles; count == 0 for an inner node
        int left, right;   ///< children; a leaf's left is its packet
    };
    struct Corners {
        openvdb::Vec3d a, b, c;
        std::size_t index;  ///< in the caller's triangle list
    };
    struct Item {  ///< a triangle while building
        openvdb::Vec3f lo, hi, centroid;
        int triangle;
    };
    static int leftCount(int count);
    static int nodeCount(int count);
    void build(int index, int first, int count, std::vector<Item>& items);
    static double toTriangle(const openvdb::Vec3d& p, const Corners& t, Closest& out);
    /// Adds t to `out` if its box meets `box` (of diagonal `diagonal`).
    static void addFace(const Corners& t, const openvdb::BBoxd& box, double diagonal, FaceSet& out);
    /// Calls f(leaf) for every leaf whose box meets `box`.
    template <typename F>
    void eachLeafMeeting(const openvdb::BBoxd& box, F f) const;

    std::vector<Node> nodes_;
    std::vector<Corners> triangles_;       ///< in leaf order
    std::vector<int> slotOf_;              ///< caller's index -> position in triangles_
    std::vector<int> leafOf_;              ///< position in triangles_ -> its leaf in nodes_
    std::vector<TrianglePacket> packets_;  ///< of each leaf
};

/// For each triangle, whether it crosses another triangle it shares no vertex with: candidates
/// from `tree` (built over these triangles), decided by CGAL's exact predicates; multithreaded.
/// With `only`, just the pairs with a triangle t where (*only)[t] is set.
std::vector<char> selfIntersectingTriangles(const MeshDistance& tree,
                                            const std::vector<openvdb::Vec3d>& positions,
                                            const std::vector<openvdb::Vec3I>& triangles,
                                            const std::vector<char>* only = nullptr);

}  // namespace volt
