#include "voxelize/SampleShape.h"

#include "volume/Progress.h"

#include <openvdb/tree/LeafNode.h>
#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <cmath>
#include <stdexcept>

namespace volt {
namespace {

using openvdb::Coord;
using openvdb::Vec3d;
using LeafT = openvdb::FloatTree::LeafNodeType;
constexpr int kLeafDim = static_cast<int>(LeafT::DIM);

int floorToLeaf(double x) { return static_cast<int>(std::floor(x / kLeafDim)) * kLeafDim; }

}  // namespace

Volume sampleShape(const Shape& shape, const SampleSettings& settings) {
    const double h = settings.voxelSize;
    if (!(h > 0.0) || !std::isfinite(h)) throw std::invalid_argument("voxel size must be positive");
    const Filter& filter = settings.filter;
    const double bandWS = filter.radius * h;

    // Leaf-aligned index box covering the shape and its filter band.
    const openvdb::BBoxd bounds = shape.boundsWS();
    for (int a = 0; a < 3; ++a)
        if (!std::isfinite(bounds.min()[a]) || !std::isfinite(bounds.max()[a]))
            throw std::invalid_argument("the model is unbounded: intersect a halfspace with a bounded shape");
    Coord lo, hi;
    double blocks = 1.0;
    for (int a = 0; a < 3; ++a) {
        lo[a] = floorToLeaf((bounds.min()[a] - bandWS) / h - 1.0);
        hi[a] = floorToLeaf((bounds.max()[a] + bandWS) / h + 1.0) + kLeafDim;
        blocks *= double(hi[a] - lo[a]) / kLeafDim;
    }
    if (!(blocks <= settings.maxBlocks))
        throw std::invalid_argument("the grid would need " + std::to_string(static_cast<long long>(blocks)) +
                                    " blocks of 8^3 voxels; use a larger voxel size");
    const Coord nBlocks((hi[0] - lo[0]) / kLeafDim, (hi[1] - lo[1]) / kLeafDim, (hi[2] - lo[2]) / kLeafDim);

    // A block whose center is farther from the surface than its half diagonal plus the band
    // holds no fractional density: the distance is 1-Lipschitz.
    const double halfDiagonalWS = 0.5 * (kLeafDim - 1) * h * std::sqrt(3.0);
    tbb::enumerable_thread_specific<openvdb::FloatTree> trees(0.0f);
    Progress progress("voxelize", static_cast<std::uint64_t>(nBlocks[2]));

    tbb::parallel_for(tbb::blocked_range<int>(0, nBlocks[2]), [&](const tbb::blocked_range<int>& range) {
        openvdb::FloatTree& tree = trees.local();
        for (int bz = range.begin(); bz != range.end(); ++bz) {
            for (int by = 0; by < nBlocks[1]; ++by) {
                for (int bx = 0; bx < nBlocks[0]; ++bx) {
                    const Coord origin = lo + Coord(bx * kLeafDim, by * kLeafDim, bz * kLeafDim);
                    const Vec3d centerWS = (origin.asVec3d() + 0.5 * (kLeafDim - 1)) * h;
                    const double dc = shape.signedDistance(centerWS);
                    if (dc >= halfDiagonalWS + bandWS) continue;
                    if (dc <= -(halfDiagonalWS + bandWS)) {
                        tree.addTile(1, origin, 1.0f, true);
                        continue;
                    }
                    auto leaf = std::make_unique<LeafT>(origin, 0.0f, false);
                    bool any = false;
                    for (auto it = leaf->beginValueAll(); it; ++it) {
                        const Coord ijk = it.getCoord();
                        const double d = shape.signedDistance(ijk.asVec3d() * h);
                        if (d >= bandWS) continue;
                        it.setValue(static_cast<float>(filter.density(d / h)));
                        it.setValueOn();
                        any = true;
                    }
                    if (any) tree.addLeaf(leaf.release());
                }
            }
            progress.advance();
        }
    });

    auto grid = openvdb::FloatGrid::create(0.0f);
    openvdb::FloatTree& out = grid->tree();
    for (openvdb::FloatTree& t : trees) out.merge(t, openvdb::MERGE_ACTIVE_STATES);
    out.prune();

    Volume volume;
    volume.density = grid;
    volume.kind = VolumeKind::Sampled;
    volume.filter = filter.name();
    volume.filterRadius = filter.radius;
    volume.valueRange = openvdb::Vec2d(0.0, 1.0);
    volume.setTransform(openvdb::math::Transform::createLinearTransform(h));
    return volume;
}

}  // namespace volt
