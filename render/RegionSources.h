#pragma once
// What a BrickField's construction learns of one region (a lower internal node's 16^3 bricks)
// from the grid's topology alone: which bricks have content - a leaf among the 8 sources their
// cells' corners read, or sources of more than one value - and the constants the region holds.
// No leaf's values are read.
//
//   const RegionSources s(acc, regionOrigin);
//   if (s.content(a, b) >> c & 1) ... brick (a, b, c) of the region needs its own record ...
//   s.constants(bits);  // every constant at the region's sources, sorted, each once
//
// A brick's sources are leaf positions (a, b, c) + {0,1}^3 of the region and one more along each
// axis: 17^3 positions, each a leaf or a constant (a tile's value). The content of a row of 16
// bricks along z is a few word operations on rows of those positions: a brick is one constant
// when the 7 edges of a spanning tree of its 8 corners join equal constants, and an edge that
// touches a leaf never does. The cost grows with the region's positions, not its bricks' 8
// sources each. Constants compare as floats (a brick of 0 and -0 is one constant, one of NaN is
// not), as the records' lookups do.

#include <openvdb/openvdb.h>

#include <cstdint>
#include <vector>

namespace volt {

class RegionSources {
public:
    static constexpr int kBricks = 16;          ///< bricks per region edge
    static constexpr int kSide = kBricks + 1;   ///< source positions per edge
    using Lower = openvdb::FloatTree::RootNodeType::ChildNodeType::ChildNodeType;

    /// The sources of the region whose first voxel is origin (a multiple of 128 on each axis).
    RegionSources(const openvdb::FloatGrid::ConstAccessor& acc, const openvdb::Coord& origin);

    /// Bit c: whether brick (a, b, c) of the region has content; a, b in [0, 16).
    std::uint16_t content(int a, int b) const { return content_[a * kBricks + b]; }
    /// Every distinct constant (its bits) at the region's 17^3 positions, sorted.
    void constants(std::vector<std::uint32_t>& out) const;

private:
    static int at(int x, int y, int z) { return (x * kSide + y) * kSide + z; }  // z fastest, as OpenVDB
    float value_[kSide * kSide * kSide];  ///< a constant; 0 at a leaf
    std::uint32_t leaf_[kSide * kSide];           ///< per (x, y): bit z where a leaf is
    std::uint16_t content_[kBricks * kBricks];
};

}  // namespace volt
