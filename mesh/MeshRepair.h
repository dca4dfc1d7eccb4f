#pragma once
// Prepares a triangle soup for inside/outside decisions, without changing its shape:
// - welds vertices at identical positions (STL files repeat them per triangle);
// - drops degenerate triangles (repeated or collinear corners) and duplicates (the same three
//   vertices, in either orientation);
// - orients each edge-connected component consistently, then turns every component whose
//   enclosed volume is negative outward - unless it lies inside another component, where an
//   inward-facing shell is a cavity.
// Holes, self-intersections and overlapping components are left to the winding number.
//
//   SolidMesh solid = volt::repairForSolid(mesh, {.rimTolerance = 0.25 * voxelSize});
//   volt::MeshDistance tree(solid.positions, solid.triangles);
//   volt::excludeSelfIntersecting(solid, tree);   // solid.clean is final now

#include "mesh/MeshDistance.h"
#include "mesh/TriangleMesh.h"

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
    std::vector<int> component;  ///< of each triangle, edge-connected
    /// Of each triangle, its part: components joined by open edges that cancel (mesh/Rims.h),
    /// numbered by one of its components.
    std::vector<int> part;
    /// For each triangle, bit k set when its edge (k, k + 1) is a rim: not traversed as often
    /// forwards as backwards (an open boundary, or a seam of differently oriented faces), and
    /// not cancelled by other such edges lying on it (mesh/Rims.h). Only around rims does
    /// the winding number change without a jump across a face.
    std::vector<char> rim;
    /// For each triangle, bit k set when its edge (k, k + 1) is a rim with no other triangle on
    /// it: where a sheet ends (an orientation seam is a rim but not a border).
    std::vector<char> border;
    /// For each triangle: its component's holes can all be patched (mesh/HoleFill.h): every
    /// open edge of it is a border, and no loop runs on along a seam that other patches cancel.
    std::vector<char> patchable;
    /// For each triangle: its part - components joined by seams that cancel - is an open sheet.
    /// Its holes span more than a tenth of its area, and either some of them cannot be patched
    /// (they run along seams, or an open edge has more than one triangle), or patched it would be
    /// thinner than RepairSettings::minSolidThickness, or its faces do not
    /// lie on the winding number's step from outside to inside: the whole mesh's winding number
    /// at them, less their own jump, is on average within 0.3 of a whole number (0 on a lone
    /// sheet, 1/2 on a closed surface). Such a part encloses nothing the winding number can tell
    /// (the 0.5 threshold falls near its faces); it is voxelized as a shell.
    std::vector<char> sheet;
};

struct RepairReport {
    std::size_t weldedVertices = 0, degenerate = 0, duplicates = 0, reoriented = 0, components = 0;
    std::size_t boundaryEdges = 0;     ///< edges of one triangle
    std::size_t nonManifoldEdges = 0;  ///< edges of more than two triangles
    std::size_t rimEdges = 0;          ///< open edges that no other open edge cancels (SolidMesh::rim)
    std::size_t sheetComponents = 0;   ///< components of parts that are sheets (SolidMesh::sheet)
    std::size_t sheetParts = 0;        ///< parts that are sheets
    std::size_t holedParts = 0;        ///< parts with rims that are not sheets: solids with holes
};

struct RepairSettings {
    /// Open edges within this of open edges running the other way cancel (SolidMesh::rim).
    double rimTolerance = 0.0;
    /// A part with large holes stays a sheet when, closed by flat patches, it is on average
    /// thinner than this (twice its volume over its area): filled, it would thin out or vanish
    /// where a shell keeps its thickness. The voxelizer gives its shells' thickness.
    double minSolidThickness = 0.0;
    bool findSheets = true;  ///< false: no part is a sheet
};

/// Everything above; `clean` does not yet account for self-intersections.
SolidMesh repairForSolid(const TriangleMesh& mesh, const RepairSettings& settings, RepairReport* report = nullptr);
/// The triangles t with (flags[t] != 0) == value, with their per-triangle data; positions stay.
SolidMesh selectTriangles(const SolidMesh& mesh, const std::vector<char>& flags, bool value);
/// Clears `clean` on every component with a triangle crossing another, and returns how many
/// of its triangles cross another (components already not clean are not searched). `tree` is
/// built over mesh's triangles; it finds the candidate pairs.
std::size_t excludeSelfIntersecting(SolidMesh& mesh, const MeshDistance& tree);

}  // namespace volt
