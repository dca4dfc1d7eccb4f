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

#include <openvdb/Types.h>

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

private:
    struct Node {
        openvdb::Vec3f lo, hi;
        int first, count;  ///< a leaf's triangles; count == 0 for an inner node
        int left, right;
    };
    struct Corners {
        openvdb::Vec3d a, b, c;
        std::size_t index;  ///< in the caller's triangle list
    };
    int build(int first, int count, std::vector<Corners>& tris);
    static double toTriangle(const openvdb::Vec3d& p, const Corners& t, Closest& out);

    std::vector<Node> nodes_;
    std::vector<Corners> triangles_;  ///< in leaf order
    std::vector<int> slotOf_;         ///< caller's index -> position in triangles_
};

/// For each triangle, whether it crosses another triangle it shares no vertex with (CGAL's box
/// intersection and exact triangle predicates).
std::vector<char> selfIntersectingTriangles(const std::vector<openvdb::Vec3d>& positions,
                                            const std::vector<openvdb::Vec3I>& triangles);

}  // namespace volt
