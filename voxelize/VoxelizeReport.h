#pragma once
// What `volt voxelize` did to a mesh, for the report it prints on standard error (on a terminal,
// or with --verbose): what was read and repaired, how each part was signed, the grid, and the
// time of each stage.
//
//   volt::VoxelizeReport report;
//   volt::Volume v = volt::voxelizeMesh(mesh, settings, path, &report);
//   std::fputs(volt::formatReport(report).c_str(), stderr);

#include "mesh/MeshRepair.h"

#include <openvdb/Types.h>

#include <cstddef>
#include <string>

namespace volt {

struct VoxelizeReport {
    std::string path;
    std::size_t triangles = 0;  ///< as read
    RepairReport repair;
    std::size_t selfIntersecting = 0;  ///< triangles crossing another, in otherwise closed parts
    std::size_t exactParts = 0;        ///< closed, manifold and apart: signed by pseudo-normals
    std::size_t windingParts = 0;      ///< signed by the winding number
    std::size_t shellParts = 0;        ///< open sheets (or, with --shell, every part) made shells
    std::size_t sheetShells = 0;       ///< of those, parts that the rule told to be sheets
    std::size_t filledParts = 0;       ///< of the parts with rims, those the rule made solids
    /// Holes patched (mesh/HoleFill.h), and those that could not be, left to the winding
    /// number (loops along seams are not counted: they are not holes that could be patched).
    std::size_t patchedHoles = 0, unpatchedHoles = 0;
    double shellThickness = 0.0;       ///< of the shells, world units (0: none)
    double voxelSize = 0.0;
    openvdb::Coord dimensions{0, 0, 0};  ///< of the active voxels' bounding box
    std::size_t activeVoxels = 0;
    // Seconds of each stage; read and write are filled by the caller.
    double readSeconds = 0.0, repairSeconds = 0.0, analysisSeconds = 0.0, samplingSeconds = 0.0,
           writeSeconds = 0.0;
};

/// Several lines, each ending in a newline, starting with "volt voxelize: PATH".
std::string formatReport(const VoxelizeReport& report);
/// One line, ending in a newline, of what the voxelizer decided for the user and how to undo
/// it: how many parts the rule made shells and how many solids with holes it patched, each with
/// the flag that does the other; empty when it decided nothing.
std::string formatDecisions(const VoxelizeReport& report);

}  // namespace volt
