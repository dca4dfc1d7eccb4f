#pragma once
// Where the walks that volume-sample a model (voxelize/BandSampler.h, csg/SampleSolid.cpp) put
// what they find: one thread's density and color trees, written a leaf at a time, and the
// parallel loop over the top cells of an index box that merges the threads' trees at the end.
//
//   volt::walkTopCells(volt::topCells(boxIS), wantColor, "voxelize", out, [&](volt::SparseWriter& w) {
//       return [&](const openvdb::Coord& origin) { ...  w.set(ijk, density, color); ... };
//   });
//
// Inside the cell of one leaf (8^3), writes go to a leaf of the thread's own between
// beginLeaf() and endLeaf(), added to the tree only if it holds a voxel.

#include "util/Cancel.h"
#include "util/Progress.h"
#include "volume/Volume.h"
#include "voxelize/Filter.h"

#include <openvdb/tree/LeafNode.h>
#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <memory>
#include <vector>

namespace volt {

constexpr int kTopCell = 32;  ///< a multiple of the leaf size
constexpr int kLeafCell = 8;

class SparseWriter {
public:
    SparseWriter(openvdb::FloatTree& density, openvdb::Vec3STree* color) : density_(density), color_(color) {}

    bool hasColor() const { return color_ != nullptr; }

    void beginLeaf(const openvdb::Coord& origin) {
        leafDensity_ = std::make_unique<openvdb::FloatTree::LeafNodeType>(origin, 0.0f, false);
        if (color_)
            leafColor_ =
                std::make_unique<openvdb::Vec3STree::LeafNodeType>(origin, openvdb::Vec3s(0.0f), false);
    }

    void endLeaf() {
        if (leafDensity_->onVoxelCount() > 0) {
            density_.addLeaf(leafDensity_.release());
            if (color_) color_->addLeaf(leafColor_.release());
        }
        leafDensity_.reset();
        leafColor_.reset();
    }

    void set(const openvdb::Coord& ijk, float density, const openvdb::Vec3s& c) {
        if (leafDensity_) {
            leafDensity_->setValueOn(ijk, density);
            if (leafColor_) leafColor_->setValueOn(ijk, c);
        } else {
            density_.setValueOn(ijk, density);
            if (color_) color_->setValueOn(ijk, c);
        }
    }

    /// A cell wholly inside: tiles of leaf size, or voxels when the cell is smaller than a leaf.
    void fillInside(const openvdb::CoordBBox& box, const openvdb::Vec3s& c) {
        if (box.dim()[0] < kLeafCell) {
            for (auto it = box.begin(); it; ++it) set(*it, 1.0f, c);
            return;
        }
        for (int z = box.min()[2]; z <= box.max()[2]; z += kLeafCell)
            for (int y = box.min()[1]; y <= box.max()[1]; y += kLeafCell)
                for (int x = box.min()[0]; x <= box.max()[0]; x += kLeafCell) {
                    density_.addTile(1, openvdb::Coord(x, y, z), 1.0f, true);
                    if (color_) color_->addTile(1, openvdb::Coord(x, y, z), c, true);
                }
    }

private:
    openvdb::FloatTree& density_;
    openvdb::Vec3STree* color_;
    std::unique_ptr<openvdb::FloatTree::LeafNodeType> leafDensity_;
    std::unique_ptr<openvdb::Vec3STree::LeafNodeType> leafColor_;
};

/// The origins of the cells of `size` (a power of two), aligned to multiples of it, that cover box.
inline std::vector<openvdb::Coord> alignedCells(const openvdb::CoordBBox& box, int size) {
    auto floorTo = [size](int v) { return v >= 0 ? v / size * size : -((-v + size - 1) / size) * size; };
    const openvdb::Coord lo(floorTo(box.min()[0]), floorTo(box.min()[1]), floorTo(box.min()[2]));
    std::vector<openvdb::Coord> cells;
    for (long z = lo[2]; z <= box.max()[2]; z += size)
        for (long y = lo[1]; y <= box.max()[1]; y += size)
            for (long x = lo[0]; x <= box.max()[0]; x += size) cells.emplace_back(int(x), int(y), int(z));
    return cells;
}

inline std::vector<openvdb::Coord> topCells(const openvdb::CoordBBox& box) {
    return alignedCells(box, kTopCell);
}

/// Calls makeWalk(writer) once per task for a callable walk(origin) and runs it on each of the
/// top cells (kTopCell^3, aligned to multiples of kTopCell), in parallel with progress; then sets
/// out.density (and out.color when `color`) to the merged, pruned trees.
template <typename MakeWalk>
void walkTopCells(const std::vector<openvdb::Coord>& cells, bool color, const char* progressLabel,
                  Volume& out, MakeWalk makeWalk) {
    tbb::enumerable_thread_specific<openvdb::FloatTree> densities(0.0f);
    tbb::enumerable_thread_specific<openvdb::Vec3STree> colors(openvdb::Vec3s(0.0f));
    Progress progress(progressLabel, cells.size());
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, cells.size(), 1),
                      [&](const tbb::blocked_range<std::size_t>& r) {
                          SparseWriter writer(densities.local(), color ? &colors.local() : nullptr);
                          auto walk = makeWalk(writer);
                          for (std::size_t i = r.begin(); i != r.end(); ++i) {
                              throwIfCancelled();  // util/Cancel.h: Python's Ctrl-C
                              walk(cells[i]);
                              progress.advance();
                          }
                      });
    progress.finish();

    out.density = openvdb::FloatGrid::create(0.0f);
    for (openvdb::FloatTree& t : densities) out.density->tree().merge(t, openvdb::MERGE_ACTIVE_STATES);
    out.density->tree().prune();
    out.color.reset();
    if (color) {
        out.color = openvdb::Vec3SGrid::create(openvdb::Vec3s(0.0f));
        for (openvdb::Vec3STree& t : colors) out.color->tree().merge(t, openvdb::MERGE_ACTIVE_STATES);
        out.color->tree().prune();
    }
}

/// Gives a walk's result its frame (voxel (i, j, k) centered at (i, j, k) * voxelSize) and the
/// metadata of a volume sampled with `filter`.
inline void markSampled(Volume& out, double voxelSize, const Filter& filter) {
    out.setTransform(openvdb::math::Transform::createLinearTransform(voxelSize));
    out.kind = VolumeKind::Sampled;
    out.filter = filter.name();
    out.filterRadius = filter.radius;
    out.valueRange = openvdb::Vec2d(0.0, 1.0);
}

}  // namespace volt
