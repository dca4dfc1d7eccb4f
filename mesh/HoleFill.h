#pragma once
// Patches for the holes of solids: a scan misses patches of its surface, and where the winding
// number fills a hole there is no surface across it to volume-sample, so the density jumps from
// 0 to 1 in whole voxels (a staircase). Each hole - a loop of open edges, each the border of one
// triangle - is triangulated, refined to the density of the edges around it and faired
// (CGAL's Polygon Mesh Processing, after Liepa 2003: the patch minimizes a discrete bending
// energy and continues the surrounding surface's tangent plane), so the filled part is one smooth
// closed surface that the pseudo-normals or the winding number sign as any other.
//
//   HolePatches p = volt::patchHoles(solid, fill, voxelSize);
//   // p.triangles index solid.positions, then p.positions

#include "mesh/MeshRepair.h"

#include <cstddef>
#include <vector>

namespace volt {

struct HolePatches {
    std::vector<openvdb::Vec3d> positions;  ///< new vertices, numbered after the mesh's
    std::vector<openvdb::Vec3I> triangles;
    /// For each patch triangle, a triangle of the mesh on its hole's border (its color source).
    std::vector<std::size_t> border;
    std::size_t holes = 0;    ///< loops patched
    std::size_t skipped = 0;  ///< loops left to the winding number (see patchHoles)
};

/// Patches the holes of the triangles t with fill[t] != 0. A hole is a boundary loop of those
/// triangles (non-manifold vertices and edges are split apart first) whose every edge is a
/// border (SolidMesh::border): a loop through seams that other patches cancel is not a hole.
/// Holes whose loop spans less than two voxels are triangulated without refining; loops longer
/// than kMaxHoleEdges, and any CGAL cannot triangulate, are skipped.
HolePatches patchHoles(const SolidMesh& mesh, const std::vector<char>& fill, double voxelSize);

/// The longest loop patched: the triangulation's search grows with the cube of the loop's
/// length where its Delaunay search space fails.
constexpr std::size_t kMaxHoleEdges = 20000;

}  // namespace volt
