#pragma once
// A bounding-box hierarchy over a fixed set of boxes, for finding which of many boxes overlap a
// query box in time that grows with the answer, not with the set (the CSG sampler's union of
// 10,000 parts: each cell asks only the few parts near it).
//
//   volt::BoxTree tree(boxes);
//   std::vector<std::uint32_t> hits;
//   tree.overlapping(cellBox, hits);   // appends indices into `boxes`, ascending

#include <openvdb/Types.h>

#include <cstdint>
#include <vector>

namespace volt {

class BoxTree {
public:
    explicit BoxTree(const std::vector<openvdb::BBoxd>& boxes);

    /// Appends to `out` the indices of the boxes that overlap `query` (touching counts), ascending.
    void overlapping(const openvdb::BBoxd& query, std::vector<std::uint32_t>& out) const;

private:
    struct Node {
        openvdb::BBoxd box;
        std::uint32_t first = 0, count = 0,
                      right = 0;  ///< a leaf: items [first, first + count); inner: count 0
    };
    std::uint32_t build(std::uint32_t first, std::uint32_t count);

    std::vector<openvdb::BBoxd> boxes_;
    std::vector<std::uint32_t> items_;  ///< box indices, grouped by leaf
    std::vector<Node> nodes_;           ///< depth first: an inner node's left child follows it
};

}  // namespace volt
