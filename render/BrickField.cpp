#include "render/BrickField.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <bit>
#include <limits>
#include <stdexcept>
#include <string>

namespace volt {

namespace {

using Leaf = openvdb::FloatTree::LeafNodeType;
using Lower = openvdb::FloatTree::RootNodeType::ChildNodeType::ChildNodeType;  // 16^3 leaves, 128^3 voxels
static_assert(Leaf::DIM == BrickField::kBrick, "bricks are the grid's leaves");
static_assert(Lower::DIM == BrickField::kBrick * BrickField::kRegion, "regions are the grid's lower internal nodes");
constexpr int kRegionVoxels = Lower::DIM;
constexpr int kPage = BrickField::kRegion * BrickField::kRegion * BrickField::kRegion;
constexpr float kInf = std::numeric_limits<float>::infinity();

openvdb::Coord times(const openvdb::Coord& c, int s) { return openvdb::Coord(c[0] * s, c[1] * s, c[2] * s); }

// The value at each leaf position of a region and one more along each axis (17^3, x fastest):
// a leaf's values, or the constant there. Read from the lower internal nodes' tables, not
// through an accessor: a region asks for 4913 of them.
class RegionSources {
public:
    static constexpr int kSide = BrickField::kRegion + 1;
    struct Source {
        const float* data;  ///< a leaf's 512 values, or null for a constant
        float value;
    };

    RegionSources(const openvdb::FloatGrid::ConstAccessor& acc, const openvdb::Coord& origin) : sources_(kSide * kSide * kSide) {
        for (int n = 0; n < 8; ++n) {
            const openvdb::Coord o = origin + times(openvdb::Coord(n & 1, (n >> 1) & 1, n >> 2), kRegionVoxels);
            const Lower* node = acc.probeConstNode<Lower>(o);
            for (int z = (n >> 2) * 16; z < (n >> 2 ? kSide : 16); ++z)
                for (int y = ((n >> 1) & 1) * 16; y < ((n >> 1) & 1 ? kSide : 16); ++y)
                    for (int x = (n & 1) * 16; x < (n & 1 ? kSide : 16); ++x) {
                        Source& s = sources_[(z * kSide + y) * kSide + x];
                        if (!node) {
                            s = {nullptr, acc.getValue(o)};
                            continue;
                        }
                        const openvdb::Index i = ((x & 15) << 8) | ((y & 15) << 4) | (z & 15);  // OpenVDB's: x slowest
                        if (node->isChildMaskOn(i)) s = {node->getTable()[i].getChild()->buffer().data(), 0.0f};
                        else s = {nullptr, node->getTable()[i].getValue()};
                    }
        }
    }
    const Source& at(int x, int y, int z) const { return sources_[(z * kSide + y) * kSide + x]; }
    /// The sources of brick (a, b, c) of the region, as a Record indexes them.
    void brick(int a, int b, int c, const Source* out[8]) const {
        for (int n = 0; n < 8; ++n) out[n] = &at(a + (n & 1), b + ((n >> 1) & 1), c + (n >> 2));
    }
    /// Whether all 8 are one constant, and which.
    static bool constant(const Source* const s[8], float& v) {
        v = s[0]->value;
        for (int n = 0; n < 8; ++n)
            if (s[n]->data || s[n]->value != v) return false;
        return true;
    }

private:
    std::vector<Source> sources_;
};

// The ranges and slope bounds (BrickField::Block) of a brick's 2^3 macrocells, into out (x
// fastest), from its 9^3 samples in OpenVDB's order (x slowest, z fastest). Row by row along z:
// each row's range and steps along z over each half, and its steps to the rows before it along x
// and y, then each macrocell gathers its 5 x 5 rows.
void macrocellRanges(const float* v, BrickField::Block out[8]) {
    constexpr int S = BrickField::kStored, M = BrickField::kMacroSize;
    // Per row and half: [x][y][h]. Loops without conditions, which the compiler vectorizes.
    float lo[S][S][2], hi[S][S][2], dz[S][S][2], dx[S][S][2] = {}, dy[S][S][2] = {};
    auto halves = [](const float* e, float& first, float& second, auto op) {
        first = e[0], second = e[M];
        for (int z = 1; z <= M; ++z) first = op(first, e[z]), second = op(second, e[M + z]);
    };
    auto lower = [](float a, float b) { return std::min(a, b); };
    auto upper = [](float a, float b) { return std::max(a, b); };
    for (int x = 0; x < S; ++x)
        for (int y = 0; y < S; ++y) {
            const float* row = v + (x * S + y) * S;
            halves(row, lo[x][y][0], lo[x][y][1], lower);
            halves(row, hi[x][y][0], hi[x][y][1], upper);
            float d[S];  // d[z]: the step into z; d[0] does not count, d[4] counts for the first half only
            d[0] = 0.0f;
            for (int z = 1; z < S; ++z) d[z] = std::abs(row[z] - row[z - 1]);
            dz[x][y][0] = std::max({d[1], d[2], d[3], d[4]}), dz[x][y][1] = std::max({d[5], d[6], d[7], d[8]});
            if (x > 0) {
                for (int z = 0; z < S; ++z) d[z] = std::abs(row[z] - row[z - S * S]);
                halves(d, dx[x][y][0], dx[x][y][1], upper);
            }
            if (y > 0) {
                for (int z = 0; z < S; ++z) d[z] = std::abs(row[z] - row[z - S]);
                halves(d, dy[x][y][0], dy[x][y][1], upper);
            }
        }
    for (int m = 0; m < 8; ++m) {
        const int x0 = (m & 1) * M, y0 = ((m >> 1) & 1) * M, h = m >> 2;
        float l = kInf, u = -kInf, step[3] = {0, 0, 0};
        for (int x = x0; x <= x0 + M; ++x)
            for (int y = y0; y <= y0 + M; ++y) {
                l = std::min(l, lo[x][y][h]), u = std::max(u, hi[x][y][h]), step[2] = std::max(step[2], dz[x][y][h]);
                step[0] = std::max(step[0], x > x0 ? dx[x][y][h] : 0.0f);
                step[1] = std::max(step[1], y > y0 ? dy[x][y][h] : 0.0f);
            }
        // The slope rounded up a little: a stride must never reach a crossing.
        out[m] = {l, u, 1.001f * std::sqrt(step[0] * step[0] + step[1] * step[1] + step[2] * step[2])};
    }
}

BrickField::Block merged(const BrickField::Block& a, const BrickField::Block& b) {
    return {std::min(a.lo, b.lo), std::max(a.hi, b.hi), std::max(a.slope, b.slope)};
}

}  // namespace

BrickField::BrickField(openvdb::FloatGrid::ConstPtr grid, std::size_t maxBytes, std::size_t copyBytes)
    : grid_(std::move(grid)), background_(grid_->background()) {
    openvdb::CoordBBox box = grid_->evalActiveVoxelBoundingBox();
    if (box.empty()) box = openvdb::CoordBBox(openvdb::Coord(0), openvdb::Coord(0));
    box.expand(1);
    lo_ = box.min();
    dims_ = box.dim();
    openvdb::Coord regionDims;
    double regionCount = 1.0, brickCount = 1.0;
    for (int a = 0; a < 3; ++a) {
        origin_[a] = lo_[a] & ~(kRegionVoxels - 1);
        bricks_[a] = ((box.max()[a] - origin_[a]) >> 3) + 1;
        regionDims[a] = (bricks_[a] + kRegion - 1) / kRegion;
        regionCount *= regionDims[a];
        brickCount *= bricks_[a];
    }
    auto tooBig = [&](double bytes) {
        return std::length_error("a render index of " + std::to_string(dims_[0]) + "x" + std::to_string(dims_[1]) + "x" +
                                 std::to_string(dims_[2]) + " voxels would need " +
                                 std::to_string(static_cast<long long>(bytes / (1 << 20))) + " MiB");
    };
    // The brick numbers and the dense levels (blocks of 32^3 cells and up: a 64th of the bricks,
    // and a seventh more).
    const double denseBytes = brickCount * (sizeof(std::uint32_t) + 1.0 / 64.0 * 8.0 / 7.0 * sizeof(Block));
    if (denseBytes > double(maxBytes)) throw tooBig(denseBytes);
    auto regionOf = [&](std::size_t i) {
        return openvdb::Coord(int(i % regionDims[0]), int(i / regionDims[0] % regionDims[1]), int(i / regionDims[0] / regionDims[1]));
    };

    // Which regions are one constant: no lower node in the region or in the next along x, y, z
    // (whose first samples its last bricks read), and one value in all of them.
    const std::size_t regions = static_cast<std::size_t>(regionCount);
    std::vector<std::uint8_t> mixed(regions);
    std::vector<float> regionValue(regions);
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, regions), [&](const tbb::blocked_range<std::size_t>& r) {
        auto acc = grid_->getConstAccessor();
        for (std::size_t i = r.begin(); i != r.end(); ++i) {
            const openvdb::Coord o = origin_ + times(regionOf(i), kRegionVoxels);
            regionValue[i] = acc.getValue(o);
            for (int n = 0; n < 8 && !mixed[i]; ++n) {
                const openvdb::Coord p = o + times(openvdb::Coord(n & 1, (n >> 1) & 1, n >> 2), kRegionVoxels);
                mixed[i] = acc.probeConstNode<Lower>(p) || acc.getValue(p) != regionValue[i];
            }
        }
    });
    std::vector<std::size_t> mixedRegions;
    for (std::size_t i = 0; i < regions; ++i)
        if (mixed[i]) mixedRegions.push_back(i);
    // Each mixed region's bricks, x fastest, through this page of the slots.
    std::vector<std::uint32_t> pages(mixedRegions.size() * kPage);

    // In each mixed region, which bricks have a leaf among their sources (their count), and the
    // constants of the others and of those sources. A page holds a constant's bits until it
    // holds record numbers.
    std::vector<std::uint32_t> contentCount(mixedRegions.size());
    std::vector<std::vector<std::uint32_t>> regionConstants(mixedRegions.size());
    std::vector<std::uint64_t> content(mixedRegions.size() * kPage / 64);
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, mixedRegions.size()), [&](const tbb::blocked_range<std::size_t>& r) {
        auto acc = grid_->getConstAccessor();
        for (std::size_t m = r.begin(); m != r.end(); ++m) {
            const RegionSources sources(acc, origin_ + times(regionOf(mixedRegions[m]), kRegionVoxels));
            std::uint32_t* page = &pages[m * kPage];
            std::vector<std::uint32_t>& values = regionConstants[m];
            for (int n = 0; n < kPage; ++n) {
                const RegionSources::Source* s[8];
                sources.brick(n & 15, (n >> 4) & 15, n >> 8, s);
                float v;
                if (RegionSources::constant(s, v)) {
                    page[n] = std::bit_cast<std::uint32_t>(v);
                    if (values.empty() || values.back() != page[n]) values.push_back(page[n]);
                } else {
                    content[(m * kPage + n) / 64] |= std::uint64_t(1) << (n % 64);
                    ++contentCount[m];
                    for (const RegionSources::Source* source : s)  // its constant sources read a shared copy
                        if (!source->data) values.push_back(std::bit_cast<std::uint32_t>(source->value));
                }
            }
            std::sort(values.begin(), values.end());
            values.erase(std::unique(values.begin(), values.end()), values.end());
        }
    });

    // Records: one per distinct constant (keyed by its bits, so that -0 and NaN are values like
    // any other), then each mixed region's bricks with content, region by region.
    std::vector<std::uint32_t> constantBits;
    for (std::size_t i = 0; i < regions; ++i)
        if (!mixed[i]) constantBits.push_back(std::bit_cast<std::uint32_t>(regionValue[i]));
    for (const auto& values : regionConstants) constantBits.insert(constantBits.end(), values.begin(), values.end());
    std::sort(constantBits.begin(), constantBits.end());
    constantBits.erase(std::unique(constantBits.begin(), constantBits.end()), constantBits.end());
    auto constantRecord = [&](std::uint32_t bits) {
        return std::uint32_t(std::lower_bound(constantBits.begin(), constantBits.end(), bits) - constantBits.begin());
    };
    constantRecords_ = std::uint32_t(constantBits.size());
    std::vector<std::uint32_t> firstRecord(mixedRegions.size());
    double recordCount = constantRecords_;
    for (std::size_t m = 0; m < mixedRegions.size(); ++m) firstRecord[m] = std::uint32_t(recordCount), recordCount += contentCount[m];
    const double bytes = denseBytes + recordCount * (sizeof(Record) + 9 * sizeof(Block) + sizeof(float));
    if (bytes > double(maxBytes) || recordCount >= double(kFlat)) throw tooBig(bytes);
    const double copiesBytes = recordCount * kStoredSamples * sizeof(float);
    const bool copy = copiesBytes <= double(copyBytes) && bytes + copiesBytes <= double(maxBytes);

    const std::size_t records = static_cast<std::size_t>(recordCount);
    records_.resize(records);
    macro_.resize(records * 8);
    brickRanges_.resize(records);
    if (copy) copies_.resize(records * kStoredSamples);
    constants_.resize(constantRecords_);
    for (std::uint32_t k = 0; k < constantRecords_; ++k) {
        constants_[k] = std::bit_cast<float>(constantBits[k]);
        std::fill_n(records_[k].source, 8, Record::constant(&constants_[k]));
        if (copy) std::fill_n(&copies_[std::size_t(k) * kStoredSamples], kStoredSamples, constants_[k]);
        // Its ranges are its value (a NaN leaves them empty).
        const Block constant{std::min(kInf, constants_[k]), std::max(-kInf, constants_[k]), 0.0f};
        std::fill_n(&macro_[std::size_t(k) * 8], 8, constant);
        brickRanges_[k] = constant;
    }

    // The records of the bricks with content, their sources, samples and ranges, and every
    // brick's number.
    slot_.resize(static_cast<std::size_t>(brickCount));
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, regions), [&](const tbb::blocked_range<std::size_t>& r) {
        auto acc = grid_->getConstAccessor();
        float scratch[kStoredSamples];
        for (std::size_t i = r.begin(); i != r.end(); ++i) {
            const openvdb::Coord base = times(regionOf(i), kRegion);
            const openvdb::Coord end(std::min(base[0] + kRegion, bricks_[0]), std::min(base[1] + kRegion, bricks_[1]),
                                     std::min(base[2] + kRegion, bricks_[2]));
            if (!mixed[i]) {
                const std::uint32_t record = constantRecord(std::bit_cast<std::uint32_t>(regionValue[i]));
                for (int c = base[2]; c < end[2]; ++c)
                    for (int b = base[1]; b < end[1]; ++b) std::fill_n(&slot_[brickIndex(base[0], b, c)], end[0] - base[0], record);
                continue;
            }
            const std::size_t m = std::lower_bound(mixedRegions.begin(), mixedRegions.end(), i) - mixedRegions.begin();
            const RegionSources sources(acc, origin_ + times(base, kBrick));
            const std::uint32_t* page = &pages[m * kPage];
            std::uint32_t next = firstRecord[m];
            for (int n = 0; n < kPage; ++n) {
                const int a = base[0] + (n & 15), b = base[1] + ((n >> 4) & 15), c = base[2] + (n >> 8);
                const bool inside = a < end[0] && b < end[1] && c < end[2];
                if (!(content[(m * kPage + n) / 64] >> (n % 64) & 1)) {
                    if (inside) slot_[brickIndex(a, b, c)] = constantRecord(page[n]);
                    continue;
                }
                const RegionSources::Source* s[8];
                sources.brick(n & 15, (n >> 4) & 15, n >> 8, s);
                Record& record = records_[next];
                for (int k = 0; k < 8; ++k)
                    record.source[k] = s[k]->data ? Record::leaf(s[k]->data)
                                                  : Record::constant(&constants_[constantRecord(std::bit_cast<std::uint32_t>(s[k]->value))]);
                // The 9^3 samples in OpenVDB's order: runs of 8 along z from one source, and the 9th.
                float* samples = copy ? &copies_[std::size_t(next) * kStoredSamples] : scratch;
                for (int x = 0; x < kStored; ++x)
                    for (int y = 0; y < kStored; ++y) {
                        const int n0 = (x >> 3) | (y >> 3) << 1, offset = ((x & 7) << 6) | ((y & 7) << 3);
                        float* row = &samples[copyIndex(x, y, 0)];
                        for (int z = 0; z < kBrick; ++z) row[z] = record.at(n0, offset | z);
                        row[kBrick] = record.at(n0 | 4, offset);
                    }
                Block* macro = &macro_[std::size_t(next) * 8];
                macrocellRanges(samples, macro);
                Block brick{kInf, -kInf, 0.0f};
                for (int sub = 0; sub < 8; ++sub) brick = merged(brick, macro[sub]);
                brickRanges_[next] = brick;
                if (inside) slot_[brickIndex(a, b, c)] = next;
                ++next;
            }
        }
    });
    buildCoarseLevels();
    if (copy) {  // the copies hold every sample: the grid and the sources are no longer read
        records_ = {};
        grid_.reset();
    }
}

void BrickField::buildCoarseLevels() {
    // Blocks of 4^3 bricks, then coarser and coarser blocks of 2^3 of the level below.
    constexpr int kPer = 4;
    Ranges first;
    for (int a = 0; a < 3; ++a) first.dims[a] = (bricks_[a] + kPer - 1) / kPer;
    first.blocks.assign(static_cast<std::size_t>(first.dims[0]) * first.dims[1] * first.dims[2], Block{kInf, -kInf, 0.0f});
    tbb::parallel_for(tbb::blocked_range<int>(0, first.dims[2]), [&](const tbb::blocked_range<int>& r) {
        for (int cz = r.begin(); cz != r.end(); ++cz)
            for (int cy = 0; cy < first.dims[1]; ++cy)
                for (int cx = 0; cx < first.dims[0]; ++cx) {
                    Block& block = first.blocks[first.index(cx, cy, cz)];
                    for (int c = cz * kPer; c < std::min((cz + 1) * kPer, bricks_[2]); ++c)
                        for (int b = cy * kPer; b < std::min((cy + 1) * kPer, bricks_[1]); ++b)
                            for (int a = cx * kPer; a < std::min((cx + 1) * kPer, bricks_[0]); ++a)
                                block = merged(block, brickRanges_[recordOf(a, b, c)]);
                }
    });
    coarse_.assign(1, std::move(first));
    while (coarse_.back().dims != openvdb::Coord(1)) {
        const Ranges& fine = coarse_.back();
        Ranges coarse;
        for (int a = 0; a < 3; ++a) coarse.dims[a] = (fine.dims[a] + 1) / 2;
        coarse.blocks.assign(static_cast<std::size_t>(coarse.dims[0]) * coarse.dims[1] * coarse.dims[2], Block{kInf, -kInf, 0.0f});
        tbb::parallel_for(tbb::blocked_range<int>(0, coarse.dims[2]), [&](const tbb::blocked_range<int>& r) {
            for (int cz = r.begin(); cz != r.end(); ++cz)
                for (int c = 2 * cz; c < std::min(2 * cz + 2, fine.dims[2]); ++c)
                    for (int b = 0; b < fine.dims[1]; ++b)
                        for (int a = 0; a < fine.dims[0]; ++a) {
                            Block& big = coarse.blocks[coarse.index(a / 2, b / 2, cz)];
                            big = merged(big, fine.at(a, b, c));
                        }
        });
        coarse_.push_back(std::move(coarse));  // invalidates fine
    }
}

openvdb::Coord BrickField::levelDims(int level) const {
    return level == 0 ? macroDims() : level == 1 ? bricks_ : coarse_[level - 2].dims;
}

std::size_t BrickField::bytes() const {
    std::size_t blocks = macro_.size() + brickRanges_.size();
    for (const Ranges& level : coarse_) blocks += level.blocks.size();
    return (slot_.size() + gradientSlot_.size()) * sizeof(std::uint32_t) + constants_.size() * sizeof(float) +
           records_.size() * sizeof(Record) + blocks * sizeof(Block) + copies_.size() * sizeof(float) +
           gradients_.size() * sizeof(openvdb::Vec3f);
}

void BrickField::cornersOutside(int i, int j, int k, float c[8]) const {
    for (int n = 0; n < 8; ++n) c[n] = voxel(i + (n & 1), j + ((n >> 1) & 1), k + ((n >> 2) & 1));
}

openvdb::Vec3d BrickField::gradient(const openvdb::Vec3d& pIS) const {
    if (gradientSlot_.empty()) return sampledGradient(pIS);
    const double fx0 = std::floor(pIS[0]), fy0 = std::floor(pIS[1]), fz0 = std::floor(pIS[2]);
    const int x = int(fx0) - origin_[0], y = int(fy0) - origin_[1], z = int(fz0) - origin_[2];
    if (static_cast<unsigned>(x) >= static_cast<unsigned>(bricks_[0] * kBrick) ||
        static_cast<unsigned>(y) >= static_cast<unsigned>(bricks_[1] * kBrick) ||
        static_cast<unsigned>(z) >= static_cast<unsigned>(bricks_[2] * kBrick))
        return sampledGradient(pIS);
    const std::uint32_t slot = gradientSlot_[(std::size_t(z >> 3) * bricks_[1] + (y >> 3)) * bricks_[0] + (x >> 3)];
    if (slot == kFlat) return openvdb::Vec3d(0.0);
    const openvdb::Vec3f* g = &gradients_[std::size_t(slot) * kStoredSamples + copyIndex(x & 7, y & 7, z & 7)];
    constexpr int sx = kStored * kStored, sy = kStored;
    const float fx = float(pIS[0] - fx0), fy = float(pIS[1] - fy0), fz = float(pIS[2] - fz0);
    openvdb::Vec3d out;
    for (int a = 0; a < 3; ++a) {
        const float c[8] = {g[0][a], g[sx][a], g[sy][a], g[sx + sy][a], g[1][a], g[sx + 1][a], g[sy + 1][a], g[sx + sy + 1][a]};
        out[a] = trilinear(c, fx, fy, fz);
    }
    return out;
}

void BrickField::buildGradients(std::size_t maxBytes) {
    // A brick's gradient is zero throughout when it and its 26 neighbours are one constant
    // record (outside the bricks, one of the background's value).
    const std::size_t n = slot_.size();
    std::vector<std::uint32_t> slots(n, kFlat);
    std::uint32_t next = 0;
    for (int c = 0; c < bricks_[2]; ++c)
        for (int b = 0; b < bricks_[1]; ++b)
            for (int a = 0; a < bricks_[0]; ++a) {
                const std::uint32_t own = slot_[brickIndex(a, b, c)];
                bool flat = own < constantRecords_;
                for (int m = 0; m < 27 && flat; ++m) {
                    const int na = a + m % 3 - 1, nb = b + (m / 3) % 3 - 1, nc = c + m / 9 - 1;
                    const bool inside = na >= 0 && nb >= 0 && nc >= 0 && na < bricks_[0] && nb < bricks_[1] && nc < bricks_[2];
                    flat = inside ? slot_[brickIndex(na, nb, nc)] == own : constants_[own] == background_;
                }
                if (!flat) slots[brickIndex(a, b, c)] = next++;
            }
    const double need = double(bytes()) + double(n) * sizeof(std::uint32_t) + double(next) * kStoredSamples * sizeof(openvdb::Vec3f);
    if (need > double(maxBytes))
        throw std::length_error("the render index of " + std::to_string(dims_[0]) + "x" + std::to_string(dims_[1]) + "x" +
                                std::to_string(dims_[2]) + " voxels with its gradients would need " +
                                std::to_string(static_cast<long long>(need / (1 << 20))) + " MiB");
    gradients_.resize(std::size_t(next) * kStoredSamples);
    tbb::parallel_for(tbb::blocked_range<int>(0, bricks_[2]), [&](const tbb::blocked_range<int>& r) {
        for (int c = r.begin(); c != r.end(); ++c)
            for (int b = 0; b < bricks_[1]; ++b)
                for (int a = 0; a < bricks_[0]; ++a) {
                    const std::uint32_t slot = slots[brickIndex(a, b, c)];
                    if (slot == kFlat) continue;
                    openvdb::Vec3f* g = &gradients_[std::size_t(slot) * kStoredSamples];
                    const openvdb::Coord o = origin_ + times(openvdb::Coord(a, b, c), kBrick);
                    for (int x = 0; x < kStored; ++x)
                        for (int y = 0; y < kStored; ++y)
                            for (int z = 0; z < kStored; ++z) {
                                const int i = o[0] + x, j = o[1] + y, k = o[2] + z;
                                g[copyIndex(x, y, z)] = openvdb::Vec3f(0.5f * (voxel(i + 1, j, k) - voxel(i - 1, j, k)),
                                                                       0.5f * (voxel(i, j + 1, k) - voxel(i, j - 1, k)),
                                                                       0.5f * (voxel(i, j, k + 1) - voxel(i, j, k - 1)));
                            }
                }
    });
    gradientSlot_ = std::move(slots);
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
