#pragma once
// Prepares a triangle soup for inside/outside decisions, without changing its shape:
// - welds vertices at identical positions (STL files repeat them per triangle);
// - drops degenerate triangles (repeated or collinear corners) and duplicates (the same three
//   vertices, in either orientation);
// - orients each edge-connected component consistently, then turns every component whose
//   enclosed volume is negative outward - unless it lies inside another component, where an
//   inward-facing shell is a cavity.
// Holes, self-intersections and overlapping components are left to the winding number.

#include "voxelize/TriangleMesh.h"

#include <cstddef>
#include <vector>

namespace volt {

struct SolidMesh {
    std::vector<openvdb::Vec3d> positions;
    std::vector<openvdb::Vec3I> triangles;
    std::vector<std::size_t> source;  ///< for each triangle, its index in the original mesh
    /// For each triangle: its component is closed, manifold, free of self-intersections and
    /// apart from every other component, so the pseudo-normal at the closest point tells inside
    /// from outside exactly (Baerentzen and Aanaes 2005) and no winding number is needed there.
    std::vector<char> clean;
};

struct RepairReport {
    std::size_t weldedVertices = 0, degenerate = 0, duplicates = 0, reoriented = 0, components = 0;
};

SolidMesh repairForSolid(const TriangleMesh& mesh, RepairReport* report = nullptr);

}  // namespace volt
