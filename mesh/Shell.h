#pragma once
// Shells: the parts of a mesh that are open sheets (mesh/MeshRepair.h) - or, for a hollow
// object, every face - voxelized as solids of a given thickness centered on the faces.
//
// The density is the filter's fraction of the slab within half the thickness w of the face: the
// half-space profile at -w less the one at +w, exact for a plane, so a shell thinner than the
// filter keeps the slab's volume as its mass. Near a sheet's border (SolidMesh::border) it is
// multiplied by the half-space profile across the border, measured along the sheet: a thin
// sheet ends square there, as a thickened sheet does, and its mass is its area times the
// thickness. (Rounding the ends - the points within w of the faces - would add a half cylinder
// along every border, and more than that once filtered: 12% on a quad 64 voxels wide.) A shell
// thicker than the filter's diameter ends rounded: its inside is filled by whole cells, which
// know only the distance to the faces.
//
//   const double w = volt::defaultShellVoxels(filter) * voxelSize;
//   volt::Volume shell = volt::sampleShell(mesh, sheets, band, w);
//   volt::unite(solid, shell);

#include "volume/Volume.h"
#include "voxelize/BandSampler.h"
#include "voxelize/Filter.h"
#include "mesh/MeshRepair.h"
#include "mesh/TriangleMesh.h"

namespace volt {

/// The thinnest shell, in voxels, whose density stays above 0.55 half a voxel from its middle,
/// so that its 0.5 isosurface is closed on the grid wherever it lies (2.4 for box 3).
double defaultShellVoxels(const Filter& filter);

/// Samples the triangles of `sheets` (colors from `source`, by SolidMesh::source) as a shell of
/// `thickness` world units over band.boxIS.
Volume sampleShell(const TriangleMesh& source, const SolidMesh& sheets, const BandSettings& band,
                   double thickness);

/// The union of `shell` with `into` (same transform): the larger density, with its color.
void unite(Volume& into, const Volume& shell);

}  // namespace volt
