#include "render/RegionSources.h"

#include <algorithm>
#include <bit>
#include <iterator>

namespace volt {

RegionSources::RegionSources(const openvdb::FloatGrid::ConstAccessor& acc, const openvdb::Coord& origin) {
    static_assert(Lower::DIM == 8 * kBricks, "a region is a lower internal node of leaves of 8^3");
    std::fill(std::begin(leaf_), std::end(leaf_), 0u);
    // The region's own node (positions 0-15 on each axis), then the faces, edges and corner of the
    // nodes after it along x, y and z (position 16).
    for (int n = 0; n < 8; ++n) {
        const int dx = n & 1, dy = (n >> 1) & 1, dz = n >> 2;
        const int d = int(Lower::DIM);
        const openvdb::Coord o = origin + openvdb::Coord(dx * d, dy * d, dz * d);
        const int x0 = dx * kBricks, x1 = dx ? kSide : kBricks, y0 = dy * kBricks, y1 = dy ? kSide : kBricks,
                  z0 = dz * kBricks, z1 = dz ? kSide : kBricks;
        const Lower* node = acc.probeConstNode<Lower>(o);
        if (!node) {  // a tile above the lower nodes
            const float value = acc.getValue(o);
            for (int x = x0; x < x1; ++x)
                for (int y = y0; y < y1; ++y) std::fill(&value_[at(x, y, z0)], &value_[at(x, y, z1)], value);
            continue;
        }
        const auto& children = node->getChildMask();
        const auto* table = node->getTable();
        for (int x = x0; x < x1; ++x)
            for (int y = y0; y < y1; ++y)
                for (int z = z0; z < z1; ++z) {
                    const openvdb::Index i = ((x & 15) << 8) | ((y & 15) << 4) | (z & 15);  // OpenVDB's: z fastest
                    if (children.isOn(i)) {
                        leaf_[x * kSide + y] |= 1u << z;
                        value_[at(x, y, z)] = 0.0f;
                    } else {
                        value_[at(x, y, z)] = table[i].getValue();
                    }
                }
    }
    // Per column (x, y): bit z where positions z and z + 1 differ or either is a leaf. The z
    // edges of a brick's 4 columns touch all 8 of its corners, so they find every leaf; three
    // edges at z that join the columns - (a, b) to (a, b + 1) along y, and each of those to the
    // next along x - need only compare values.
    std::uint32_t alongZ[kSide * kSide], alongX[kBricks * kSide];
    for (int x = 0; x < kSide; ++x)
        for (int y = 0; y < kSide; ++y) {
            const float* v = &value_[at(x, y, 0)];
            std::uint32_t d = 0;
            for (int z = 0; z < kBricks; ++z) d |= std::uint32_t(v[z] != v[z + 1]) << z;
            const std::uint32_t l = leaf_[x * kSide + y];
            alongZ[x * kSide + y] = (d | l | l >> 1) & 0xFFFF;
            if (x == kBricks) continue;
            const float* next = &value_[at(x + 1, y, 0)];
            d = 0;
            for (int z = 0; z < kBricks; ++z) d |= std::uint32_t(v[z] != next[z]) << z;
            alongX[x * kSide + y] = d;
        }
    for (int a = 0; a < kBricks; ++a)
        for (int b = 0; b < kBricks; ++b) {
            const float *v = &value_[at(a, b, 0)], *next = &value_[at(a, b + 1, 0)];
            std::uint32_t alongY = 0;
            for (int z = 0; z < kBricks; ++z) alongY |= std::uint32_t(v[z] != next[z]) << z;
            content_[a * kBricks + b] =
                std::uint16_t(alongZ[a * kSide + b] | alongZ[a * kSide + b + 1] | alongZ[(a + 1) * kSide + b] |
                              alongZ[(a + 1) * kSide + b + 1] | alongY | alongX[a * kSide + b] | alongX[a * kSide + b + 1]);
        }
}

void RegionSources::constants(std::vector<std::uint32_t>& out) const {
    out.clear();
    for (int r = 0; r < kSide * kSide; ++r)
        for (int z = 0; z < kSide; ++z)
            if (!(leaf_[r] >> z & 1)) {
                const std::uint32_t bits = std::bit_cast<std::uint32_t>(value_[r * kSide + z]);
                if (out.empty() || out.back() != bits) out.push_back(bits);  // runs of one value are common
            }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
}

}  // namespace volt
