#include "texture/Bake.h"

#include "util/MemoryBudget.h"
#include "util/Progress.h"

#include <openvdb/tools/LevelSetUtil.h>
#include <openvdb/tree/LeafManager.h>

#include <tbb/parallel_for.h>

namespace volt {

Volume bakeTexture(const Volume& volume, const SolidTexture& texture) {
    volume.validate();
    const openvdb::FloatGrid& density = *volume.density;
    auto color = openvdb::Vec3SGrid::create(openvdb::Vec3s(0.0f));
    color->setTransform(volume.density->transformPtr());
    color->tree().topologyUnion(density.tree());
    if (volume.kind == VolumeKind::LevelSet)
        color->tree().topologyUnion(openvdb::tools::sdfInteriorMask(density)->tree());

    // Tiles become voxels, each with its own color: refuse what would not fit.
    const double bytes = double(color->tree().activeVoxelCount()) * (sizeof(openvdb::Vec3s) + 1.0);
    if (bytes > defaultMemoryLimit())
        throw VolumeError("coloring " + std::to_string(color->tree().activeVoxelCount()) + " voxels needs " +
                          formatGiB(bytes) + ", more than the " + formatGiB(defaultMemoryLimit()) +
                          " this machine allows");
    color->tree().voxelizeActiveTiles();

    openvdb::tree::LeafManager<openvdb::Vec3STree> leaves(color->tree());
    Progress progress("texture", leaves.leafCount());
    const openvdb::math::Transform& xform = density.transform();
    tbb::parallel_for(
        leaves.leafRange(), [&](const openvdb::tree::LeafManager<openvdb::Vec3STree>::LeafRange& range) {
            auto values = density.getConstAccessor();
            for (auto leaf = range.begin(); leaf; ++leaf) {
                for (auto v = leaf->beginValueOn(); v; ++v) {
                    const openvdb::Coord ijk = v.getCoord();
                    const openvdb::Vec3d rgb = texture.color(xform.indexToWorld(ijk), values.getValue(ijk));
                    v.setValue(openvdb::Vec3s(rgb));
                }
                progress.advance();
            }
        });
    progress.finish();

    Volume out = volume;
    out.color = color;
    return out;
}

}  // namespace volt
