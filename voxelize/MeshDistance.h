#pragma once
// Exact closest points on a triangle mesh, through CGAL's AABB tree (kept out of this header so
// that CGAL's headers compile in one file).
//
//   volt::MeshDistance dist(positions, triangles);
//   auto c = dist.closest(p);   // c.point, c.triangle, c.distance

#include <openvdb/Types.h>

#include <memory>
#include <vector>

namespace volt {

class MeshDistance {
public:
    MeshDistance(const std::vector<openvdb::Vec3d>& positions, const std::vector<openvdb::Vec3I>& triangles);
    ~MeshDistance();
    MeshDistance(const MeshDistance&) = delete;
    MeshDistance& operator=(const MeshDistance&) = delete;

    struct Closest {
        openvdb::Vec3d point;
        std::size_t triangle = 0;
        double distance = 0.0;
    };
    /// Safe to call from many threads at once. A hint (the answer for a nearby point) speeds
    /// the search up.
    Closest closest(const openvdb::Vec3d& p, const Closest* hint = nullptr) const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

/// For each triangle, whether it crosses another triangle it shares no vertex with (CGAL's box
/// intersection and exact triangle predicates).
std::vector<char> selfIntersectingTriangles(const std::vector<openvdb::Vec3d>& positions,
                                            const std::vector<openvdb::Vec3I>& triangles);

}  // namespace volt
