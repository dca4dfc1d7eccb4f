#pragma once
// The generalized winding number of a triangle mesh (Jacobson et al. 2013), evaluated fast with
// a bounding volume hierarchy (Barill et al. 2018): triangles near the query contribute their
// exact solid angle, distant clusters a second-order expansion of theirs. It is 1 inside a
// closed, outward-oriented surface and 0 outside, degrades gracefully across holes, and sums
// over overlapping components - which is why Volt decides inside/outside with it.
//
//   volt::WindingNumber w(positions, triangles);
//   double value = w(p);
//   bool inside = w.inside(p);   // value > 0.5, evaluated only as accurately as that needs

#include <openvdb/Types.h>
#include <openvdb/math/Mat3.h>

#include <limits>
#include <vector>

namespace volt {

class WindingNumber {
public:
    /// A cluster farther than beta times its radius is approximated. Worst errors measured on
    /// tests/voxelize/WindingSignTest.cpp's open, stripped mesh: 0.03 at the accurate beta,
    /// 0.1 at the coarse one (and a mean 20 times smaller), at about half its cost.
    static constexpr double kAccurateBeta = 2.5, kCoarseBeta = 1.5;
    /// How far from 0.5 a coarse value must be to decide a side.
    static constexpr double kCoarseMargin = 0.25;

    /// Triangles with an edge longer than maxEdge are split into pieces (the sum is the same),
    /// so that a query beside a long triangle opens only the pieces near it.
    WindingNumber(const std::vector<openvdb::Vec3d>& positions, const std::vector<openvdb::Vec3I>& triangles,
                  double maxEdge = std::numeric_limits<double>::infinity());
    double operator()(const openvdb::Vec3d& p, double beta = kAccurateBeta) const;
    /// Whether the winding number at p is above 0.5: coarsely, and accurately only where the
    /// coarse value is within kCoarseMargin of 0.5.
    bool inside(const openvdb::Vec3d& p) const;
    /// Triangle (a, b, c)'s share of the winding number at p: its signed solid angle over 4 pi.
    static double share(const openvdb::Vec3d& p, const openvdb::Vec3d& a, const openvdb::Vec3d& b,
                        const openvdb::Vec3d& c);

private:
    struct Node {
        openvdb::Vec3d center;  ///< area-weighted centroid
        openvdb::Vec3d dipole;  ///< sum of the triangles' area vectors
        openvdb::Mat3d moment;  ///< sum of area vector (x) (centroid - center)
        double radius2;         ///< squared, around the center, of its triangles' corners
        int first, count;       ///< the triangles of a leaf; count == 0 for an inner node
        int left, right;
    };
    struct Corners {
        openvdb::Vec3d a, b, c;
        openvdb::Vec3d centroid() const { return (a + b + c) / 3.0; }
        openvdb::Vec3d area() const {
            return 0.5 * (b - a).cross(c - a);
        }  ///< its normal, of its area's length
    };

    static int nodeCount(int count);
    void build(int index, int first, int count);  ///< sorts triangles_[first, first + count)

    std::vector<Node> nodes_;
    std::vector<Corners> triangles_;  ///< in leaf order
};

}  // namespace volt
