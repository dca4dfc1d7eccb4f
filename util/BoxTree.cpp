#include "util/BoxTree.h"

#include <algorithm>
#include <numeric>

namespace volt {

namespace {
constexpr std::uint32_t kLeafItems = 4;

bool overlap(const openvdb::BBoxd& a, const openvdb::BBoxd& b) {
    for (int i = 0; i < 3; ++i)
        if (a.min()[i] > b.max()[i] || b.min()[i] > a.max()[i]) return false;
    return true;
}
}  // namespace

BoxTree::BoxTree(const std::vector<openvdb::BBoxd>& boxes) : boxes_(boxes), items_(boxes.size()) {
    std::iota(items_.begin(), items_.end(), 0u);
    nodes_.reserve(2 * boxes.size() / kLeafItems + 2);
    if (!boxes.empty()) build(0, static_cast<std::uint32_t>(boxes.size()));
}

// Median split along the longest side of the centers' box.
std::uint32_t BoxTree::build(std::uint32_t first, std::uint32_t count) {
    const auto index = static_cast<std::uint32_t>(nodes_.size());
    nodes_.emplace_back();
    openvdb::BBoxd box = boxes_[items_[first]], centers(box.getCenter(), box.getCenter());
    for (std::uint32_t i = first; i < first + count; ++i) {
        box.expand(boxes_[items_[i]]);
        centers.expand(boxes_[items_[i]].getCenter());
    }
    nodes_[index].box = box;
    if (count <= kLeafItems) {
        nodes_[index].first = first;
        nodes_[index].count = count;
        return index;
    }
    const int axis = static_cast<int>(centers.maxExtent());
    const auto begin = items_.begin() + first, middle = begin + count / 2;
    std::nth_element(begin, middle, begin + count, [&](std::uint32_t a, std::uint32_t b) {
        return boxes_[a].getCenter()[axis] < boxes_[b].getCenter()[axis];
    });
    build(first, count / 2);
    const std::uint32_t right = build(first + count / 2, count - count / 2);
    nodes_[index].right = right;
    return index;
}

void BoxTree::overlapping(const openvdb::BBoxd& query, std::vector<std::uint32_t>& out) const {
    if (nodes_.empty()) return;
    const std::size_t start = out.size();
    std::uint32_t stack[64];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
        const Node& n = nodes_[stack[--top]];
        if (!overlap(n.box, query)) continue;
        if (n.count > 0) {
            for (std::uint32_t i = n.first; i < n.first + n.count; ++i)
                if (overlap(boxes_[items_[i]], query)) out.push_back(items_[i]);
            continue;
        }
        stack[top++] = n.right;
        stack[top++] = static_cast<std::uint32_t>(&n - nodes_.data()) + 1;
    }
    std::sort(out.begin() + static_cast<std::ptrdiff_t>(start), out.end());
}

}  // namespace volt
