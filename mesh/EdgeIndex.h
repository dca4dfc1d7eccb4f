#pragma once
// Nearest-edge queries over a set of segments (a mesh's rims, a sheet's borders): a uniform grid
// lists each segment in the cells that points every half cell along it fall in.
//
//   volt::EdgeIndex rims(segments, 8.0 * voxelSize);
//   double d = rims.distance(p, 16.0 * voxelSize);   // or infinity, when none is that close
//   std::vector<int> near;  rims.near(p, reach, near);  double e = rims.distance(q, near);

#include <openvdb/Types.h>

#include <cstdint>
#include <utility>
#include <vector>

namespace volt {

class EdgeIndex {
public:
    EdgeIndex(std::vector<std::pair<openvdb::Vec3d, openvdb::Vec3d>> edges, double cell);

    bool empty() const { return edges_.empty(); }
    /// Fills `out` with every edge closer than `reach` to p (and maybe others).
    void near(const openvdb::Vec3d& p, double reach, std::vector<int>& out) const;
    /// The distance from p to the nearest of `edges` (infinite when there are none).
    double distance(const openvdb::Vec3d& p, const std::vector<int>& edges) const;
    /// The distance from p to the nearest edge if it is closer than `reach`, else infinity.
    double distance(const openvdb::Vec3d& p, double reach) const;

private:
    long cellOf(double x) const;
    std::uint64_t key(const openvdb::Vec3d& p) const;

    double cell_;
    std::vector<std::pair<openvdb::Vec3d, openvdb::Vec3d>> edges_;
    std::vector<std::pair<std::uint64_t, int>> entries_;  ///< (cell, edge), sorted
};

}  // namespace volt
