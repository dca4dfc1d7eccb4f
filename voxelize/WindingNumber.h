#pragma once
// The generalized winding number of a triangle mesh (Jacobson et al. 2013), evaluated fast with
// a bounding volume hierarchy (Barill et al. 2018): triangles near the query contribute their
// exact solid angle, distant clusters their dipole approximation. It is 1 inside a closed,
// outward-oriented surface and 0 outside, degrades gracefully across holes, and sums over
// overlapping components - which is why Volt decides inside/outside with it.
//
//   volt::WindingNumber w(positions, triangles);
//   bool inside = w(p) > 0.5;

#include <openvdb/Types.h>

#include <vector>

namespace volt {

class WindingNumber {
public:
    /// beta: a cluster at distance > beta * its radius is approximated (2 is accurate to ~1e-3).
    WindingNumber(const std::vector<openvdb::Vec3d>& positions, const std::vector<openvdb::Vec3I>& triangles,
                  double beta = 2.0);
    double operator()(const openvdb::Vec3d& p) const;

private:
    struct Node {
        openvdb::Vec3d center;  ///< area-weighted centroid
        openvdb::Vec3d dipole;  ///< sum of the triangles' area vectors
        double radius2;         ///< (beta * radius)^2 around the center
        int first, count;       ///< the triangles of a leaf; count == 0 for an inner node
        int left, right;
    };
    struct Corners {
        openvdb::Vec3d a, b, c;
    };

    int build(int first, int count, std::vector<int>& order, const std::vector<openvdb::Vec3d>& centroids,
              const std::vector<openvdb::Vec3d>& areas, const std::vector<Corners>& corners);

    double beta_;
    std::vector<Node> nodes_;
    std::vector<Corners> triangles_;  ///< in leaf order
};

}  // namespace volt
