#pragma once
// Baking a texture into a volume's color grid, once, so that renders read colors by trilinear
// lookup. The color grid covers only the object: the density grid's active voxels and tiles
// (a sampled object's filter band and inside, a scan's measured voxels) and, for a level set,
// its band and interior. Each voxel gets the texture at its center's object-space (world)
// position, given the density there.
//
//   volt::Volume textured = volt::bakeTexture(volt::readVolume("nut.vdb"), *texture);

#include "texture/SolidTexture.h"
#include "volume/Volume.h"

namespace volt {

/// The volume with its color grid replaced. Throws VolumeError when the colored voxels would
/// not fit in memory, before anything is allocated for them.
Volume bakeTexture(const Volume& volume, const SolidTexture& texture);

}  // namespace volt
