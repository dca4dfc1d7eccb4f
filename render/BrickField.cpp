#include "render/BrickField.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <bit>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>

namespace volt {

namespace {

using Leaf = openvdb::FloatTree::LeafNodeType;
static_assert(Leaf::DIM == BrickField::kBrick, "bricks are the grid's leaves");

// The values of the leaf, or the constant value, at each of the 8 leaf positions o + 8 * {0,1}^3,
// indexed dx | dy << 1 | dz << 2: the sources of a stored brick's samples.
struct Neighbourhood {
    const float* data[8];  ///< a leaf's 8^3 values, x slowest and z fastest; null for a tile
    float value[8];

    Neighbourhood(const openvdb::FloatGrid::ConstAccessor& acc, const openvdb::Coord& o) {
        for (int n = 0; n < 8; ++n) {
            constexpr int D = Leaf::DIM;
            const openvdb::Coord p = o + openvdb::Coord(n & 1 ? D : 0, n & 2 ? D : 0, n & 4 ? D : 0);
            const Leaf* leaf = acc.probeConstLeaf(p);
            data[n] = leaf ? leaf->buffer().data() : nullptr;
            value[n] = leaf ? 0.0f : acc.getValue(p);
        }
    }
    // The brick's 9^3 samples, x fastest, into s.
    void fill(float* s) const {
        constexpr int kStored = BrickField::kStored;
        for (int z = 0; z < kStored; ++z)
            for (int y = 0; y < kStored; ++y) {
                const int n = ((y >> 3) << 1) | ((z >> 3) << 2), offset = ((y & 7) << 3) | (z & 7);
                float* row = s + (z * kStored + y) * kStored;
                if (data[n])
                    for (int x = 0; x < 8; ++x) row[x] = data[n][(x << 6) | offset];
                else
                    std::fill_n(row, 8, value[n]);
                row[8] = data[n | 1] ? data[n | 1][offset] : value[n | 1];
            }
    }
    // Whether every sample of the brick is the same value v; a leaf's values count, not its
    // presence, so the constant rim of a narrow band costs nothing. scratch holds 9^3 floats.
    bool uniform(float& v, float* scratch) const {
        bool leaves = false;
        for (int n = 0; n < 8; ++n) leaves = leaves || data[n];
        v = data[0] ? data[0][0] : value[0];
        if (!leaves) return std::all_of(value, value + 8, [&](float w) { return w == v; });
        fill(scratch);
        return std::all_of(scratch, scratch + BrickField::kStoredSamples, [&](float w) { return w == v; });
    }
};

}  // namespace

BrickField::BrickField(const openvdb::FloatGrid& grid, std::size_t maxBytes) : background_(grid.background()) {
    openvdb::CoordBBox box = grid.evalActiveVoxelBoundingBox();
    if (box.empty()) box = openvdb::CoordBBox(openvdb::Coord(0), openvdb::Coord(0));
    box.expand(1);
    lo_ = box.min();
    dims_ = box.dim();
    double brickCount = 1.0;
    for (int a = 0; a < 3; ++a) {
        origin_[a] = lo_[a] & ~(kBrick - 1);
        bricks_[a] = ((box.max()[a] - origin_[a]) >> 3) + 1;
        brickCount *= bricks_[a];
    }
    auto tooBig = [&](double bytes) {
        return std::length_error("a render copy of " + std::to_string(dims_[0]) + "x" + std::to_string(dims_[1]) + "x" +
                                 std::to_string(dims_[2]) + " voxels would need " +
                                 std::to_string(static_cast<long long>(bytes / (1 << 20))) + " MiB");
    };
    const double tableBytes = brickCount * (sizeof(std::uint32_t) + 10 * sizeof(Block));  // + every level of ranges
    if (tableBytes > double(maxBytes)) throw tooBig(tableBytes);

    // Which bricks are constant, and their values.
    const std::size_t n = static_cast<std::size_t>(brickCount);
    std::vector<float> constant(n);
    std::vector<std::uint8_t> stored(n);
    tbb::parallel_for(tbb::blocked_range<int>(0, bricks_[2]), [&](const tbb::blocked_range<int>& r) {
        auto acc = grid.getConstAccessor();
        std::vector<float> scratch(kStoredSamples);
        for (int c = r.begin(); c != r.end(); ++c)
            for (int b = 0; b < bricks_[1]; ++b)
                for (int a = 0; a < bricks_[0]; ++a) {
                    const Neighbourhood hood(acc, origin_ + openvdb::Coord(a * kBrick, b * kBrick, c * kBrick));
                    stored[brickIndex(a, b, c)] = !hood.uniform(constant[brickIndex(a, b, c)], scratch.data());
                }
    });

    // Slots: the stored bricks first, then one shared brick per distinct constant, keyed by its
    // bits so that -0 and NaN are values like any other.
    slot_.resize(n);
    std::uint32_t next = 0;
    for (std::size_t i = 0; i < n; ++i)
        if (stored[i]) slot_[i] = next++;
    storedBricks_ = next;
    std::map<std::uint32_t, std::uint32_t> shared;
    std::uint32_t lastBits = 0, lastSlot = 0;  // runs of one value (the outside, the inside) skip the map
    bool haveLast = false;
    for (std::size_t i = 0; i < n; ++i)
        if (!stored[i]) {
            const std::uint32_t bits = std::bit_cast<std::uint32_t>(constant[i]);
            if (!haveLast || bits != lastBits) {
                const auto [it, added] = shared.try_emplace(bits, next);
                if (added) ++next;
                lastBits = bits, lastSlot = it->second, haveLast = true;
            }
            slot_[i] = lastSlot;
        }
    const double bytes = tableBytes + double(next) * kStoredSamples * sizeof(float);
    if (bytes > double(maxBytes)) throw tooBig(bytes);
    samples_.resize(std::size_t(next) * kStoredSamples);
    for (const auto& [bits, s] : shared)
        std::fill_n(&samples_[std::size_t(s) * kStoredSamples], kStoredSamples,
                    std::bit_cast<float>(bits));

    tbb::parallel_for(tbb::blocked_range<int>(0, bricks_[2]), [&](const tbb::blocked_range<int>& r) {
        auto acc = grid.getConstAccessor();
        for (int c = r.begin(); c != r.end(); ++c)
            for (int b = 0; b < bricks_[1]; ++b)
                for (int a = 0; a < bricks_[0]; ++a) {
                    if (!stored[brickIndex(a, b, c)]) continue;
                    const Neighbourhood hood(acc, origin_ + openvdb::Coord(a * kBrick, b * kBrick, c * kBrick));
                    hood.fill(&samples_[std::size_t(slot_[brickIndex(a, b, c)]) * kStoredSamples]);
                }
    });
    buildRanges();
}

void BrickField::buildRanges() {
    constexpr int kPer = kBrick / kMacroSize;
    levels_.assign(1, Ranges{});
    Ranges& macro = levels_[0];
    macro.size = kMacroSize;
    for (int a = 0; a < 3; ++a) macro.dims[a] = bricks_[a] * kPer;
    const std::size_t n = static_cast<std::size_t>(macro.dims[0]) * macro.dims[1] * macro.dims[2];
    macro.blocks.resize(n);
    tbb::parallel_for(tbb::blocked_range<int>(0, bricks_[2]), [&](const tbb::blocked_range<int>& r) {
        for (int c = r.begin(); c != r.end(); ++c)
            for (int b = 0; b < bricks_[1]; ++b)
                for (int a = 0; a < bricks_[0]; ++a) {
                    int unused;
                    const float* s = brickOf(a * kBrick, b * kBrick, c * kBrick, unused);
                    if (slot_[brickIndex(a, b, c)] >= storedBricks_) {
                        // A shared constant brick: its macrocells' ranges are its value, as a
                        // scan of its samples would find (a NaN leaves the range empty).
                        const float v = s[0], inf = std::numeric_limits<float>::infinity();
                        const Block constant{std::min(inf, v), std::max(-inf, v), 0.0f};
                        for (int m = 0; m < kPer * kPer * kPer; ++m)
                            macro.blocks[macro.index(a * kPer + m % kPer, b * kPer + (m / kPer) % kPer, c * kPer + m / (kPer * kPer))] = constant;
                        continue;
                    }
                    for (int m = 0; m < kPer * kPer * kPer; ++m) {
                        const int mx = m % kPer, my = (m / kPer) % kPer, mz = m / (kPer * kPer);
                        float lo = std::numeric_limits<float>::infinity(), hi = -lo, step[3] = {0, 0, 0};
                        const int x0 = mx * kMacroSize, y0 = my * kMacroSize, z0 = mz * kMacroSize;
                        for (int z = z0; z <= z0 + kMacroSize; ++z)
                            for (int y = y0; y <= y0 + kMacroSize; ++y)
                                for (int x = x0; x <= x0 + kMacroSize; ++x) {
                                    const float v = s[storedIndex(x, y, z)];
                                    lo = std::min(lo, v);
                                    hi = std::max(hi, v);
                                    if (x > x0) step[0] = std::max(step[0], std::abs(v - s[storedIndex(x - 1, y, z)]));
                                    if (y > y0) step[1] = std::max(step[1], std::abs(v - s[storedIndex(x, y - 1, z)]));
                                    if (z > z0) step[2] = std::max(step[2], std::abs(v - s[storedIndex(x, y, z - 1)]));
                                }
                        const std::size_t i = macro.index(a * kPer + mx, b * kPer + my, c * kPer + mz);
                        // The slope rounded up a little: a stride must never reach a crossing.
                        macro.blocks[i] = {lo, hi, 1.001f * std::sqrt(step[0] * step[0] + step[1] * step[1] + step[2] * step[2])};
                    }
                }
    });

    constexpr float kInf = std::numeric_limits<float>::infinity();
    while (levels_.back().dims != openvdb::Coord(1)) {
        const Ranges& fine = levels_.back();
        Ranges coarse;
        coarse.size = fine.size * 2;
        for (int a = 0; a < 3; ++a) coarse.dims[a] = (fine.dims[a] + 1) / 2;
        coarse.blocks.assign(static_cast<std::size_t>(coarse.dims[0]) * coarse.dims[1] * coarse.dims[2], Block{kInf, -kInf, 0.0f});
        // Each coarse block gathers its (up to) eight fine ones, in the order a serial pass
        // over the fine blocks would take them.
        tbb::parallel_for(tbb::blocked_range<int>(0, coarse.dims[2]), [&](const tbb::blocked_range<int>& r) {
            for (int cz = r.begin(); cz != r.end(); ++cz)
                for (int c = 2 * cz; c < std::min(2 * cz + 2, fine.dims[2]); ++c)
                    for (int b = 0; b < fine.dims[1]; ++b)
                        for (int a = 0; a < fine.dims[0]; ++a) {
                            Block& big = coarse.blocks[coarse.index(a / 2, b / 2, cz)];
                            const Block& m = fine.at(a, b, c);
                            big = {std::min(big.lo, m.lo), std::max(big.hi, m.hi), std::max(big.slope, m.slope)};
                        }
        });
        levels_.push_back(std::move(coarse));  // invalidates fine
    }
}

std::size_t BrickField::bytes() const {
    std::size_t blocks = 0;
    for (const Ranges& level : levels_) blocks += level.blocks.size();
    return samples_.size() * sizeof(float) + blocks * sizeof(Block) +
           (slot_.size() + gradientSlot_.size()) * sizeof(std::uint32_t) + gradients_.size() * sizeof(openvdb::Vec3f);
}

float BrickField::voxel(int i, int j, int k) const {
    // Brick-local; the last sample row of each axis is the apron of the last brick.
    const int x = i - origin_[0], y = j - origin_[1], z = k - origin_[2];
    if (x < 0 || y < 0 || z < 0 || x > bricks_[0] * kBrick || y > bricks_[1] * kBrick || z > bricks_[2] * kBrick)
        return background_;
    const int a = std::min(x >> 3, bricks_[0] - 1), b = std::min(y >> 3, bricks_[1] - 1), c = std::min(z >> 3, bricks_[2] - 1);
    const float* s = &samples_[slot_[brickIndex(a, b, c)] * kStoredSamples];
    return s[storedIndex(x - a * kBrick, y - b * kBrick, z - c * kBrick)];
}

openvdb::Vec3d BrickField::gradient(const openvdb::Vec3d& pIS) const {
    if (gradientSlot_.empty()) return sampledGradient(pIS);
    const double fx0 = std::floor(pIS[0]), fy0 = std::floor(pIS[1]), fz0 = std::floor(pIS[2]);
    const int x = int(fx0) - origin_[0], y = int(fy0) - origin_[1], z = int(fz0) - origin_[2];
    if (static_cast<unsigned>(x) >= static_cast<unsigned>(bricks_[0] * kBrick) ||
        static_cast<unsigned>(y) >= static_cast<unsigned>(bricks_[1] * kBrick) ||
        static_cast<unsigned>(z) >= static_cast<unsigned>(bricks_[2] * kBrick))
        return sampledGradient(pIS);
    const std::uint32_t slot = gradientSlot_[brickIndex(x >> 3, y >> 3, z >> 3)];
    if (slot == kFlat) return openvdb::Vec3d(0.0);
    const openvdb::Vec3f* g = &gradients_[std::size_t(slot) * kStoredSamples + storedIndex(x & 7, y & 7, z & 7)];
    constexpr int sy = kStored, sz = kStored * kStored;
    const float fx = float(pIS[0] - fx0), fy = float(pIS[1] - fy0), fz = float(pIS[2] - fz0);
    openvdb::Vec3d out;
    for (int a = 0; a < 3; ++a) {
        const float c[8] = {g[0][a], g[1][a], g[sy][a], g[sy + 1][a], g[sz][a], g[sz + 1][a], g[sz + sy][a], g[sz + sy + 1][a]};
        out[a] = trilinear(c, fx, fy, fz);
    }
    return out;
}

void BrickField::buildGradients(std::size_t maxBytes) {
    // A brick's gradient is zero throughout when it and its 26 neighbours hold one constant.
    const std::size_t n = slot_.size();
    auto constantSlot = [&](std::uint32_t slot) { return slot >= storedBricks_; };  // the shared ones
    gradientSlot_.assign(n, kFlat);
    std::uint32_t next = 0;
    for (int c = 0; c < bricks_[2]; ++c)
        for (int b = 0; b < bricks_[1]; ++b)
            for (int a = 0; a < bricks_[0]; ++a) {
                const std::uint32_t own = slot_[brickIndex(a, b, c)];
                bool flat = constantSlot(own);
                for (int m = 0; m < 27 && flat; ++m) {
                    const int na = a + m % 3 - 1, nb = b + (m / 3) % 3 - 1, nc = c + m / 9 - 1;
                    const bool inside = na >= 0 && nb >= 0 && nc >= 0 && na < bricks_[0] && nb < bricks_[1] && nc < bricks_[2];
                    const float value = inside ? samples_[std::size_t(slot_[brickIndex(na, nb, nc)]) * kStoredSamples] : background_;
                    flat = (!inside || constantSlot(slot_[brickIndex(na, nb, nc)])) &&
                           value == samples_[std::size_t(own) * kStoredSamples];
                }
                if (!flat) gradientSlot_[brickIndex(a, b, c)] = next++;
            }
    const double need = double(bytes()) + double(next) * kStoredSamples * sizeof(openvdb::Vec3f);
    if (need > double(maxBytes)) {
        gradientSlot_.clear();
        throw std::length_error("the render copy of " + std::to_string(dims_[0]) + "x" + std::to_string(dims_[1]) + "x" +
                                std::to_string(dims_[2]) + " voxels with its gradients would need " +
                                std::to_string(static_cast<long long>(need / (1 << 20))) + " MiB");
    }
    gradients_.resize(std::size_t(next) * kStoredSamples);
    tbb::parallel_for(tbb::blocked_range<int>(0, bricks_[2]), [&](const tbb::blocked_range<int>& r) {
        for (int c = r.begin(); c != r.end(); ++c)
            for (int b = 0; b < bricks_[1]; ++b)
                for (int a = 0; a < bricks_[0]; ++a) {
                    const std::uint32_t slot = gradientSlot_[brickIndex(a, b, c)];
                    if (slot == kFlat) continue;
                    openvdb::Vec3f* g = &gradients_[std::size_t(slot) * kStoredSamples];
                    const openvdb::Coord o = origin_ + openvdb::Coord(a * kBrick, b * kBrick, c * kBrick);
                    for (int z = 0; z < kStored; ++z)
                        for (int y = 0; y < kStored; ++y)
                            for (int x = 0; x < kStored; ++x) {
                                const int i = o[0] + x, j = o[1] + y, k = o[2] + z;
                                g[storedIndex(x, y, z)] = openvdb::Vec3f(0.5f * (voxel(i + 1, j, k) - voxel(i - 1, j, k)),
                                                                         0.5f * (voxel(i, j + 1, k) - voxel(i, j - 1, k)),
                                                                         0.5f * (voxel(i, j, k + 1) - voxel(i, j, k - 1)));
                            }
                }
    });
}

openvdb::Vec3d BrickField::sampledGradient(const openvdb::Vec3d& pIS) const {
    // The six samples at pIS +- one voxel share their fractional position, so their weights.
    const double fx0 = std::floor(pIS[0]), fy0 = std::floor(pIS[1]), fz0 = std::floor(pIS[2]);
    const float f[3] = {static_cast<float>(pIS[0] - fx0), static_cast<float>(pIS[1] - fy0), static_cast<float>(pIS[2] - fz0)};
    const int cell[3] = {static_cast<int>(fx0), static_cast<int>(fy0), static_cast<int>(fz0)};
    auto at = [&](int a, int step) {
        int q[3] = {cell[0], cell[1], cell[2]};
        q[a] += step;
        float c[8];
        corners(q[0], q[1], q[2], c);
        return double(trilinear(c, f[0], f[1], f[2]));
    };
    return {0.5 * (at(0, 1) - at(0, -1)), 0.5 * (at(1, 1) - at(1, -1)), 0.5 * (at(2, 1) - at(2, -1))};
}

}  // namespace volt
