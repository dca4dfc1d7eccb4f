#pragma once
// Meshes and traced neurons made volumes through the API (what `volt voxelize` does): a mesh
// (mesh/MeshReader.h's formats) with its colors, repaired and its open parts decided
// (voxelize/VoxelizeMesh.h), or an SWC morphology (voxelize/VoxelizeMorphology.h). Throws
// volt::Error (api/Error.h).
//
//   volt::api::VoxelizeOptions o;  o.mesh.resolution = 512;
//   volt::api::Voxelized v = volt::api::voxelize("bunny.ply", o);
//   std::fputs(v.decisions.c_str(), stderr);                  // what the rules decided, if anything
//   volt::api::writeVolume(v.volume, "bunny.vdb");           // api/Volumes.h

#include "voxelize/VoxelizeMesh.h"
#include "voxelize/VoxelizeMorphology.h"

#include <filesystem>
#include <string>

namespace volt::api {

struct VoxelizeOptions {
    VoxelizeSettings mesh;  ///< for meshes; its resolution, voxel size and filter serve morphologies too
    std::optional<double> minRadius;  ///< SWC only: thinner neurites raised to it (default 0.75 voxel)
};

struct Voxelized {
    Volume volume;
    bool morphology = false;
    VoxelizeReport report;             ///< a mesh's: what was read, repaired and sampled
    MorphologyReport morphologyReport;  ///< a morphology's
    double seconds = 0.0;               ///< reading and sampling
    /// One line of what the voxelizer decided for the user and the flag that undoes it (meshes);
    /// empty when it decided nothing. Meant to be shown always.
    std::string decisions;
    /// The whole report, a line each (what --verbose prints).
    std::string details() const;
};

/// A mesh, or a morphology when `input` ends in .swc. Options that are for the other kind
/// (--shell for a morphology, --min-radius for a mesh) are refused naming the file.
Voxelized voxelize(const std::filesystem::path& input, const VoxelizeOptions& options);

}  // namespace volt::api
