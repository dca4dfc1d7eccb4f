#pragma once
// Volume sampling of a triangle mesh: density from the filter's profile of the exact distance
// to the closest surface point (mesh/MeshDistance.h), inside/outside from the generalized winding
// number (mesh/WindingNumber.h) after mesh/MeshRepair.h, and - unless disabled - a color
// grid where each voxel takes the color of its closest surface point. Parts that are open
// sheets (or, with `shell`, every face) become shells: the filter's fraction of the slab within
// half the thickness of the faces, united with the solid. The holes of the other open parts are
// patched with smooth surfaces first (mesh/HoleFill.h).
//
//   volt::VoxelizeSettings s;  s.resolution = 256;
//   volt::Volume v = volt::voxelizeMesh(volt::readMesh("bunny.obj"), s, "bunny.obj");

#include "volume/Volume.h"
#include "voxelize/Filter.h"
#include "mesh/TriangleMesh.h"
#include "voxelize/VoxelizeReport.h"

#include <optional>
#include <string>

namespace volt {

struct VoxelizeSettings {
    std::optional<int> resolution;    ///< voxels along the longest side of the bounding box
    std::optional<double> voxelSize;  ///< world units per voxel (wins over resolution)
    Filter filter;
    std::optional<double>
        paddingVoxels;  ///< voxels computed around the bounding box (default: filter radius + 1)
    bool color = true;  ///< make a color grid when the mesh has colors
    /// Every face becomes a shell this thick (world units), centered on it: a hollow object.
    std::optional<double> shell;
    /// Parts that are open sheets (SolidMesh::sheet) become shells this thick (world units;
    /// default: mesh/Shell.h's defaultShellVoxels() voxels).
    std::optional<double> sheetThickness;
    /// What becomes of parts with open edges: sheets shells and the others solids with their
    /// holes patched (Classify); every one a solid, sheets signed by the winding number as
    /// they are (Solids); every one a shell (Shells).
    enum class OpenParts { Classify, Solids, Shells } openParts = OpenParts::Classify;
    /// Refuse work whose grids would need more memory than this (default: 80% of the machine's).
    std::optional<double> maxMemoryBytes;
};

/// Throws MeshError "path: ..." for bad settings or a volume that would not fit in memory,
/// before allocating it. Fills `report` (but its read and write times) when given.
Volume voxelizeMesh(const TriangleMesh& mesh, const VoxelizeSettings& settings, const std::string& path,
                    VoxelizeReport* report = nullptr);

}  // namespace volt
