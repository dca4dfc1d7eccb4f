#include "render/BrickField.h"

#include "render/RegionSources.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <thread>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>

namespace volt {

namespace {

using Leaf = openvdb::FloatTree::LeafNodeType;
using Lower = openvdb::FloatTree::RootNodeType::ChildNodeType::ChildNodeType;  // 16^3 leaves, 128^3 voxels
static_assert(Leaf::DIM == BrickField::kBrick, "bricks are the grid's leaves");
static_assert(Lower::DIM == BrickField::kBrick * BrickField::kRegion,
              "regions are the grid's lower internal nodes");
constexpr int kRegionVoxels = Lower::DIM;
constexpr float kInf = std::numeric_limits<float>::infinity();

openvdb::Coord times(const openvdb::Coord& c, int s) { return openvdb::Coord(c[0] * s, c[1] * s, c[2] * s); }

// The ranges and slope bounds (BrickField::Block) of a brick's 2^3 macrocells, into out (x
// fastest), from its 9^3 samples in OpenVDB's order (x slowest, z fastest). In vectors of 4
// lanes: a half row along z, its samples z0 + 0-3 and z0 + 1-4, so that lane l of their minimum,
// maximum and difference covers the step from z0 + l to z0 + l + 1. A macrocell's 5 x 5 half
// rows, and the steps along x and y to them from the half rows before, are gathered lane by lane,
// then across the lanes. Minima, maxima and absolute differences are exact, so the result is what
// one sample at a time gives.
using Floats4 = float __attribute__((vector_size(4 * sizeof(float))));
using Ints4 = std::int32_t __attribute__((vector_size(4 * sizeof(float))));

Floats4 load4(const float* p) {
    Floats4 v;
    std::memcpy(&v, p, sizeof v);
    return v;
}
Floats4 lower4(Floats4 a, Floats4 b) { return b < a ? b : a; }
Floats4 upper4(Floats4 a, Floats4 b) { return a < b ? b : a; }
Floats4 absDiff4(Floats4 a, Floats4 b) {  // the sign bit cleared: -0 becomes 0, as std::abs makes it
    Floats4 d = a - b;
    Ints4 bits;
    std::memcpy(&bits, &d, sizeof d);
    bits &= 0x7fffffff;
    std::memcpy(&d, &bits, sizeof d);
    return d;
}
float lowest(Floats4 v) { return std::min(std::min(v[0], v[1]), std::min(v[2], v[3])); }
float highest(Floats4 v) { return std::max(std::max(v[0], v[1]), std::max(v[2], v[3])); }

void macrocellRanges(const float* v, BrickField::Block out[8]) {
    constexpr int S = BrickField::kStored, M = BrickField::kMacroSize;
    for (int m = 0; m < 8; ++m) {
        const int x0 = (m & 1) * M, y0 = ((m >> 1) & 1) * M, z0 = (m >> 2) * M;
        Floats4 lo = Floats4{} + kInf, hi = Floats4{} - kInf, dx{}, dy{}, dz{};
        for (int x = x0; x <= x0 + M; ++x)
            for (int y = y0; y <= y0 + M; ++y) {
                const float* row = v + (x * S + y) * S + z0;
                const Floats4 a = load4(row), b = load4(row + 1);
                lo = lower4(lo, lower4(a, b)), hi = upper4(hi, upper4(a, b)), dz = upper4(dz, absDiff4(b, a));
                if (x > x0) dx = upper4(dx, upper4(absDiff4(a, load4(row - S * S)), absDiff4(b, load4(row - S * S + 1))));
                if (y > y0) dy = upper4(dy, upper4(absDiff4(a, load4(row - S)), absDiff4(b, load4(row - S + 1))));
            }
        // The slopes rounded up a little: a stride must never reach a crossing.
        out[m] = {lowest(lo), highest(hi), {1.001f * highest(dx), 1.001f * highest(dy), 1.001f * highest(dz)}};
    }
}

BrickField::Block merged(const BrickField::Block& a, const BrickField::Block& b) {
    return {std::min(a.lo, b.lo),
            std::max(a.hi, b.hi),
            {std::max(a.slope[0], b.slope[0]), std::max(a.slope[1], b.slope[1]), std::max(a.slope[2], b.slope[2])}};
}

// What a block's range is before all its parts are built: any value, any slope.
constexpr BrickField::Block kAnything{-kInf, kInf, {kInf, kInf, kInf}};
constexpr BrickField::Block kEmpty{kInf, -kInf, {0.0f, 0.0f, 0.0f}};

// A block made exact while other threads may read it: field by field, each of which only
// tightens, so that any mix a reader sees is still a bound.
void publish(BrickField::Block& block, const BrickField::Block& exact) {
    std::atomic_ref<float>(block.lo).store(exact.lo, std::memory_order_relaxed);
    std::atomic_ref<float>(block.hi).store(exact.hi, std::memory_order_relaxed);
    for (int a = 0; a < 3; ++a)
        std::atomic_ref<float>(block.slope[a]).store(exact.slope[a], std::memory_order_relaxed);
}

}  // namespace

// What the constructor's phases learn of the grid, region by region.
struct BrickField::Survey {
    openvdb::Coord regionDims;
    std::size_t regions = 0;
    std::vector<std::uint8_t> mixed;  ///< a region that is not one constant
    std::vector<float> regionValue;   ///< a constant region's value
    std::vector<std::size_t> mixedRegions;
    // In each mixed region, which bricks have content (RegionSources::content's 16x16 rows, and
    // their count), and the constants at its sources.
    std::vector<std::uint32_t> contentCount;
    std::vector<std::vector<std::uint32_t>> regionConstants;
    std::vector<std::uint16_t> content;
    std::vector<std::uint32_t> constantBits;  ///< every distinct constant, sorted

    openvdb::Coord regionOf(std::size_t i) const {
        return openvdb::Coord(int(i % regionDims[0]), int(i / regionDims[0] % regionDims[1]),
                              int(i / regionDims[0] / regionDims[1]));
    }
};

BrickField::BrickField(openvdb::FloatGrid::ConstPtr grid, std::size_t maxBytes, std::size_t copyBytes,
                       std::shared_ptr<const DeferredLeaves> deferred)
    : grid_(std::move(grid)), deferred_(std::move(deferred)), background_(grid_->background()) {
    openvdb::CoordBBox box = grid_->evalActiveVoxelBoundingBox();
    if (box.empty()) box = openvdb::CoordBBox(openvdb::Coord(0), openvdb::Coord(0));
    box.expand(1);
    lo_ = box.min();
    dims_ = box.dim();
    Survey survey;
    double regionCount = 1.0, brickCount = 1.0;
    for (int a = 0; a < 3; ++a) {
        origin_[a] = lo_[a] & ~(kRegionVoxels - 1);
        bricks_[a] = ((box.max()[a] - origin_[a]) >> 3) + 1;
        survey.regionDims[a] = (bricks_[a] + kRegion - 1) / kRegion;
        regionCount *= survey.regionDims[a];
        brickCount *= bricks_[a];
    }
    // The brick numbers and the dense levels (blocks of 32^3 cells and up: a 64th of the bricks,
    // and a seventh more).
    const double denseBytes = brickCount * (sizeof(std::uint32_t) + 1.0 / 64.0 * 8.0 / 7.0 * sizeof(Block));
    if (denseBytes > double(maxBytes)) throw tooBig(denseBytes);
    survey.regions = static_cast<std::size_t>(regionCount);
    // 0s: a constant region's, not yet looked up.
    slot_ = LazyArray<std::uint32_t>(static_cast<std::size_t>(brickCount), LazyFill::Widely);
    surveyRegions(survey);
    allocateRecords(survey, denseBytes, maxBytes, copyBytes);
    Ranges first;
    for (int a = 0; a < 3; ++a) first.dims[a] = (bricks_[a] + kPerBlock - 1) / kPerBlock;
    const std::size_t blocks = static_cast<std::size_t>(first.dims[0]) * first.dims[1] * first.dims[2];
    first.blocks.assign(blocks, kEmpty);
    first.pending.assign(blocks, 0);
    first.visits.assign(blocks, 0);
    numberBricks(survey, first);
    buildCoarseLevels(std::move(first));
}

std::length_error BrickField::tooBig(double bytes) const {
    return std::length_error("a render index of " + std::to_string(dims_[0]) + "x" + std::to_string(dims_[1]) + "x" +
                             std::to_string(dims_[2]) + " voxels would need " +
                             std::to_string(static_cast<long long>(bytes / (1 << 20))) + " MiB");
}

void BrickField::surveyRegions(Survey& v) {
    // Which regions are one constant: no lower node in the region or in the next along x, y, z
    // (whose first samples its last bricks read), and one value in all of them (tiles above
    // the lower nodes: asking for a value where a leaf is would read it).
    const std::size_t regions = v.regions;
    v.mixed.assign(regions, 0);
    v.regionValue.assign(regions, 0.0f);
    tbb::parallel_for(
        tbb::blocked_range<std::size_t>(0, regions), [&](const tbb::blocked_range<std::size_t>& r) {
            auto acc = grid_->getConstAccessor();
            for (std::size_t i = r.begin(); i != r.end(); ++i) {
                const openvdb::Coord o = origin_ + times(v.regionOf(i), kRegionVoxels);
                auto corner = [&](int n) {
                    return o + times(openvdb::Coord(n & 1, (n >> 1) & 1, n >> 2), kRegionVoxels);
                };
                for (int n = 0; n < 8 && !v.mixed[i]; ++n)
                    v.mixed[i] = acc.probeConstNode<Lower>(corner(n)) != nullptr;
                if (v.mixed[i]) continue;
                v.regionValue[i] = acc.getValue(o);
                for (int n = 1; n < 8 && !v.mixed[i]; ++n) v.mixed[i] = acc.getValue(corner(n)) != v.regionValue[i];
            }
        });
    for (std::size_t i = 0; i < regions; ++i)
        if (v.mixed[i]) v.mixedRegions.push_back(i);
    // In each mixed region, which bricks have content, and every constant at its source
    // positions: the other bricks' values and the constant sources of those with content.
    constexpr int kRows = kRegion * kRegion;
    v.contentCount.assign(v.mixedRegions.size(), 0);
    v.regionConstants.assign(v.mixedRegions.size(), {});
    v.content.assign(v.mixedRegions.size() * kRows, 0);
    tbb::parallel_for(
        tbb::blocked_range<std::size_t>(0, v.mixedRegions.size()),
        [&](const tbb::blocked_range<std::size_t>& r) {
            auto acc = grid_->getConstAccessor();
            for (std::size_t m = r.begin(); m != r.end(); ++m) {
                const RegionSources sources(acc, origin_ + times(v.regionOf(v.mixedRegions[m]), kRegionVoxels));
                for (int row = 0; row < kRows; ++row) {
                    const std::uint16_t bits = sources.content(row / kRegion, row % kRegion);
                    v.content[m * kRows + row] = bits;
                    v.contentCount[m] += std::uint32_t(std::popcount(bits));
                }
                sources.constants(v.regionConstants[m]);
            }
        });
}

void BrickField::allocateRecords(Survey& v, double denseBytes, std::size_t maxBytes, std::size_t copyBytes) {
    // Records: one per distinct constant (keyed by its bits, so that -0 and NaN are values like
    // any other), then the mixed regions' bricks with content, numbered as they are built.
    std::vector<std::uint32_t>& constantBits = v.constantBits;
    for (std::size_t i = 0; i < v.regions; ++i)
        if (!v.mixed[i]) constantBits.push_back(std::bit_cast<std::uint32_t>(v.regionValue[i]));
    for (const auto& values : v.regionConstants) constantBits.insert(constantBits.end(), values.begin(), values.end());
    std::sort(constantBits.begin(), constantBits.end());
    constantBits.erase(std::unique(constantBits.begin(), constantBits.end()), constantBits.end());
    constantRecords_ = std::uint32_t(constantBits.size()) + 1;  // after record 0, which no brick has
    double recordCount = constantRecords_;
    for (const std::uint32_t count : v.contentCount) recordCount += count;
    const double bytes = denseBytes + recordCount * (sizeof(Record) + 9 * sizeof(Block) + sizeof(float));
    if (bytes > double(maxBytes) || recordCount >= double(kBuilding)) throw tooBig(bytes);
    const double copiesBytes = recordCount * kStoredSamples * sizeof(float);
    copy_ = copiesBytes <= double(copyBytes) && bytes + copiesBytes <= double(maxBytes);

    // Only the shared constants' records are written now; the others as lookups reach them.
    const std::size_t records = static_cast<std::size_t>(recordCount);
    // Records are numbered as they are built (build()), so these fill from the front.
    constexpr LazyFill kFront = LazyFill::FromFront;
    if (!copy_) records_ = LazyArray<Record>(records, kFront);
    macro_ = LazyArray<Block>(records * 8, kFront);
    brickRanges_ = LazyArray<Block>(records, kFront);
    if (copy_) copies_ = LazyArray<float>(records * kStoredSamples, kFront);
    nextRecord_.store(constantRecords_, std::memory_order_relaxed);
    if (copy_ && deferred_) leafCache_ = std::make_unique<LeafCache>(deferred_->leafCount());
    constants_.resize(constantBits.size());
    for (std::uint32_t k = 1; k < constantRecords_; ++k) {
        const float& value = constants_[k - 1] = std::bit_cast<float>(constantBits[k - 1]);
        if (!copy_) std::fill_n(records_[k].source, 8, Record::constant(&value));
        if (copy_) std::fill_n(&copies_[std::size_t(k) * kStoredSamples], kStoredSamples, value);
        // Its ranges are its value (a NaN leaves them empty).
        const Block constant{std::min(kInf, value), std::max(-kInf, value), 0.0f};
        std::fill_n(&macro_[std::size_t(k) * 8], 8, constant);
        brickRanges_[k] = constant;
    }
}

void BrickField::numberBricks(const Survey& v, Ranges& first) {
    // Every brick's number in a mixed region: a shared constant's, or its own record's, pending.
    // A constant region's number is kept once, for the region: its bricks' slots stay 0 (and
    // their pages uncommitted) until a lookup asks. The first coarse level's blocks (4^3 bricks,
    // within one region) as they are numbered: a block with a pending brick is anything until
    // refine() makes it exact.
    regionDims_ = v.regionDims;
    regionRecord_.assign(v.regions, 0);
    constexpr int kBlocks = kRegion / kPerBlock;  // per region edge
    tbb::parallel_for(
        tbb::blocked_range<std::size_t>(0, v.regions), [&](const tbb::blocked_range<std::size_t>& r) {
            auto acc = grid_->getConstAccessor();
            for (std::size_t i = r.begin(); i != r.end(); ++i) {
                const openvdb::Coord region = v.regionOf(i), base = times(region, kRegion);
                const openvdb::Coord b0 = times(region, kBlocks);
                const openvdb::Coord b1(std::min(b0[0] + kBlocks, first.dims[0]), std::min(b0[1] + kBlocks, first.dims[1]),
                                        std::min(b0[2] + kBlocks, first.dims[2]));
                if (!v.mixed[i]) {
                    const std::uint32_t k = regionRecord_[i] = constantRecord(v.regionValue[i]);
                    for (int cz = b0[2]; cz < b1[2]; ++cz)
                        for (int cy = b0[1]; cy < b1[1]; ++cy)
                            for (int cx = b0[0]; cx < b1[0]; ++cx) first.blocks[first.index(cx, cy, cz)] = brickRanges_[k];
                    continue;
                }
                const std::size_t m =
                    std::lower_bound(v.mixedRegions.begin(), v.mixedRegions.end(), i) - v.mixedRegions.begin();
                const std::uint16_t* content = &v.content[m * kRegion * kRegion];
                // A constant brick's value is at its own position: in the region's node, or the
                // tile above it.
                const openvdb::Coord o = origin_ + times(base, kBrick);
                const Lower* node = acc.probeConstNode<Lower>(o);
                const float tile = node ? 0.0f : acc.getValue(o);
                std::uint32_t lastBits = 0, lastRecord = kPending;  // none yet
                for (int cz = b0[2]; cz < b1[2]; ++cz)
                    for (int cy = b0[1]; cy < b1[1]; ++cy)
                        for (int cx = b0[0]; cx < b1[0]; ++cx) {
                            Block range = kEmpty;
                            int pending = 0;
                            for (int c = cz * kPerBlock; c < std::min((cz + 1) * kPerBlock, bricks_[2]); ++c)
                                for (int b = cy * kPerBlock; b < std::min((cy + 1) * kPerBlock, bricks_[1]); ++b)
                                    for (int a = cx * kPerBlock; a < std::min((cx + 1) * kPerBlock, bricks_[0]); ++a) {
                                        const int la = a - base[0], lb = b - base[1], lc = c - base[2];
                                        std::uint32_t& slot = slot_[brickIndex(a, b, c)];
                                        if (content[la * kRegion + lb] >> lc & 1) {
                                            slot = kPending;  // its record numbered when built
                                            ++pending;
                                            continue;
                                        }
                                        const float value =
                                            node ? node->getTable()[(la << 8) | (lb << 4) | lc].getValue() : tile;
                                        const std::uint32_t bits = std::bit_cast<std::uint32_t>(value);
                                        if (lastRecord == kPending || bits != lastBits)
                                            lastBits = bits, lastRecord = constantRecord(value);
                                        slot = lastRecord;
                                        range = merged(range, brickRanges_[lastRecord]);
                                    }
                            const std::size_t at = first.index(cx, cy, cz);
                            first.pending[at] = std::uint8_t(pending);
                            first.blocks[at] = pending ? kAnything : range;
                        }
            }
        });
}

openvdb::Coord BrickField::brickCoord(std::size_t brick) const {
    const std::size_t nx = std::size_t(bricks_[0]), ny = std::size_t(bricks_[1]);
    return openvdb::Coord(int(brick % nx), int(brick / nx % ny), int(brick / (nx * ny)));
}

std::uint32_t BrickField::regionRecord(std::size_t brick) const {
    const openvdb::Coord r = brickCoord(brick) >> std::countr_zero(unsigned(kRegion));
    return regionRecord_[(std::size_t(r[2]) * std::size_t(regionDims_[1]) + std::size_t(r[1])) *
                             std::size_t(regionDims_[0]) +
                         std::size_t(r[0])];
}

template <typename F>
void BrickField::forBricksOfBlock(int a, int b, int c, F f) const {
    for (int z = c * kPerBlock; z < std::min((c + 1) * kPerBlock, bricks_[2]); ++z)
        for (int y = b * kPerBlock; y < std::min((b + 1) * kPerBlock, bricks_[1]); ++y)
            for (int x = a * kPerBlock; x < std::min((a + 1) * kPerBlock, bricks_[0]); ++x)
                f(brickIndex(x, y, z));
}

std::uint32_t BrickField::resolve(std::size_t brick) const {
    std::atomic_ref<std::uint32_t> slot(slot_[brick]);
    if (slot.load(std::memory_order_acquire) != 0) return build(brick);
    const std::uint32_t record = regionRecord(brick);
    slot.store(record, std::memory_order_relaxed);  // the same from any thread
    return record;
}

void BrickField::buildCoarseLevels(Ranges first) {
    // Above the first level (numberBricks), coarser and coarser blocks of 2^3 of the level below.
    coarse_.assign(1, std::move(first));
    while (coarse_.back().dims != openvdb::Coord(1)) {
        const Ranges& fine = coarse_.back();
        Ranges coarse;
        for (int a = 0; a < 3; ++a) coarse.dims[a] = (fine.dims[a] + 1) / 2;
        const std::size_t n = static_cast<std::size_t>(coarse.dims[0]) * coarse.dims[1] * coarse.dims[2];
        coarse.blocks.assign(n, kEmpty);
        coarse.pending.assign(n, 0);
        tbb::parallel_for(tbb::blocked_range<int>(0, coarse.dims[2]), [&](const tbb::blocked_range<int>& r) {
            for (int cz = r.begin(); cz != r.end(); ++cz)
                for (int c = 2 * cz; c < std::min(2 * cz + 2, fine.dims[2]); ++c)
                    for (int b = 0; b < fine.dims[1]; ++b)
                        for (int a = 0; a < fine.dims[0]; ++a) {
                            const std::size_t big = coarse.index(a / 2, b / 2, cz),
                                              small = fine.index(a, b, c);
                            if (fine.pending[small]) ++coarse.pending[big];
                            coarse.blocks[big] = merged(coarse.blocks[big], fine.blocks[small]);
                        }
        });
        coarse_.push_back(std::move(coarse));  // invalidates fine
    }
}

std::uint32_t BrickField::constantRecord(float value) const {
    const std::uint32_t bits = std::bit_cast<std::uint32_t>(value);
    return 1 + std::uint32_t(std::lower_bound(constants_.begin(), constants_.end(), bits,
                                              [](float c, std::uint32_t b) {
                                                  return std::bit_cast<std::uint32_t>(c) < b;
                                              }) -
                             constants_.begin());
}

// With copies of deferred leaves, a leaf's values are needed only while the (at most 8) bricks
// that read it make their copies: the last of them lets them go, so that the leaves and the
// copies are not both held (at 512^3 they were 27 and 60 MB). Only this field's builds read them.
struct BrickField::LeafCache {
    explicit LeafCache(std::size_t n) : held(n), copies(new std::atomic<std::uint8_t>[n]) {
        for (std::size_t i = 0; i < n; ++i) copies[i].store(0, std::memory_order_relaxed);
    }
    DeferredLeaves::Held held;
    std::unique_ptr<std::atomic<std::uint8_t>[]> copies;  ///< bricks that have copied the leaf
};

BrickField::~BrickField() {
    for (std::size_t c = 0; gradientChunks_ && c < (gradientCount_ + kGradientChunk - 1) / kGradientChunk; ++c)
        delete[] gradientChunks_[c].load();
}

const float* BrickField::leafValues(const Lower& node, openvdb::Index n, std::size_t& leaf) const {
    if (!deferred_) return node.getTable()[n].getChild()->buffer().data();
    if (!leafCache_) return deferred_->values(node, n);
    leaf = deferred_->index(node, n);
    return leafCache_->held.get(*deferred_, leaf);
}

void BrickField::copiedFrom(std::size_t leaf, const openvdb::Coord& p) const {
    // The bricks that read it: p and those before it along x, y and z, within the field.
    int readers = 0;
    for (int e = 0; e < 8; ++e) {
        const int a = p[0] - (e & 1), b = p[1] - ((e >> 1) & 1), c = p[2] - (e >> 2);
        readers += a >= 0 && b >= 0 && c >= 0 && a < bricks_[0] && b < bricks_[1] && c < bricks_[2];
    }
    if (leafCache_->copies[leaf].fetch_add(1, std::memory_order_acq_rel) + 1 == readers)
        leafCache_->held.drop(leaf);
}

std::uint32_t BrickField::build(std::size_t brick) const {
    std::atomic_ref<std::uint32_t> slot(slot_[brick]);
    std::uint32_t s = slot.load(std::memory_order_acquire);
    while (s & kPending) {
        if (s & kBuilding) {  // another thread's: wait for it
            slot.wait(s, std::memory_order_acquire);
            s = slot.load(std::memory_order_acquire);
            continue;
        }
        if (!slot.compare_exchange_weak(s, s | kBuilding, std::memory_order_acquire)) continue;
        // Numbered in the order they are built, so that the records' memory fills from the front;
        // a brick whose build failed keeps its number for the next try.
        std::uint32_t record = s & ~kPending;
        if (record == 0) record = nextRecord_.fetch_add(1, std::memory_order_relaxed);
        try {
            fill(record, brick);
        } catch (...) {  // pending again: whoever asks next tries again (and fails the same way)
            slot.store(kPending | record, std::memory_order_release);
            slot.notify_all();
            throw;
        }
        slot.store(record, std::memory_order_release);
        slot.notify_all();
        refine(brick);
        return record;
    }
    return s;
}

void BrickField::fill(std::uint32_t record, std::size_t brick) const {
    const openvdb::Coord at = brickCoord(brick), o = origin_ + times(at, kBrick);
    // The sources, as the construction classified them (a tile's value is a shared constant).
    openvdb::tree::ValueAccessor<const openvdb::FloatTree, /*IsSafe=*/false> acc(grid_->tree());
    Record r;
    std::size_t leaves[8];  // with leafCache_: each leaf source's number, else none
    for (int n = 0; n < 8; ++n) {
        leaves[n] = ~std::size_t(0);
        const openvdb::Coord p = o + times(openvdb::Coord(n & 1, (n >> 1) & 1, n >> 2), kBrick);
        const Lower* node = acc.probeConstNode<Lower>(p);
        const openvdb::Index i = node ? Lower::coordToOffset(p) : 0;
        if (node && node->isChildMaskOn(i)) {
            r.source[n] = Record::leaf(leafValues(*node, i, leaves[n]));
            continue;
        }
        r.source[n] = Record::constant(
            &constants_[constantRecord(node ? node->getTable()[i].getValue() : acc.getValue(p)) - 1]);
    }
    // The 9^3 samples in OpenVDB's order: runs of 8 along z from one source, and the 9th.
    float scratch[kStoredSamples];
    float* samples = copy_ ? &copies_[std::size_t(record) * kStoredSamples] : scratch;
    for (int x = 0; x < kStored; ++x)
        for (int y = 0; y < kStored; ++y) {
            const int n0 = (x >> 3) | (y >> 3) << 1, offset = ((x & 7) << 6) | ((y & 7) << 3);
            float* row = &samples[copyIndex(x, y, 0)];
            const float* source = Record::values(r.source[n0]);
            if (Record::mask(r.source[n0]))
                std::memcpy(row, source + offset, kBrick * sizeof(float));  // a leaf's row
            else
                std::fill_n(row, kBrick, *source);  // a constant
            row[kBrick] = r.at(n0 | 4, offset);
        }
    Block* macro = &macro_[std::size_t(record) * 8];
    macrocellRanges(samples, macro);
    Block whole = kEmpty;
    for (int sub = 0; sub < 8; ++sub) whole = merged(whole, macro[sub]);
    brickRanges_[record] = whole;
    if (!copy_) records_[record] = r;
    for (int n = 0; n < 8; ++n)
        if (leaves[n] != ~std::size_t(0))
            copiedFrom(leaves[n], at + openvdb::Coord(n & 1, (n >> 1) & 1, n >> 2));
}

void BrickField::visitPending(int a, int b, int c) const {
    Ranges& r = coarse_[0];
    const std::size_t i = r.index(a, b, c);
    std::atomic_ref<std::uint8_t> visits(r.visits[i]);
    // Only a block whose rays have built most of it: the rest of a block that rays reach in a
    // corner (the far side of a surface) is leaves no ray needs.
    if (std::atomic_ref<std::uint8_t>(r.pending[i]).load(std::memory_order_relaxed) > kBuildPending) return;
    if (visits.load(std::memory_order_relaxed) > 1 || visits.fetch_add(1, std::memory_order_relaxed) != 1)
        return;
    forBricksOfBlock(a, b, c, [this](std::size_t brick) { recordOf(brick); });
}

void BrickField::refine(std::size_t brick) const {
    openvdb::Coord at = brickCoord(brick) >> std::countr_zero(unsigned(kPerBlock));
    for (std::size_t level = 0; level < coarse_.size(); ++level) {
        Ranges& r = coarse_[level];
        const std::size_t i = r.index(at[0], at[1], at[2]);
        // The last part to become exact makes the block exact (and has seen the others' writes).
        if (std::atomic_ref<std::uint8_t>(r.pending[i]).fetch_sub(1, std::memory_order_acq_rel) != 1) return;
        Block exact = kEmpty;
        if (level == 0) {
            forBricksOfBlock(at[0], at[1], at[2], [&](std::size_t b) {
                exact = merged(
                    exact,
                    brickRanges_[std::atomic_ref<std::uint32_t>(slot_[b]).load(std::memory_order_acquire)]);
            });
        } else {
            const Ranges& fine = coarse_[level - 1];
            for (int c = 2 * at[2]; c < std::min(2 * at[2] + 2, fine.dims[2]); ++c)
                for (int b = 2 * at[1]; b < std::min(2 * at[1] + 2, fine.dims[1]); ++b)
                    for (int a = 2 * at[0]; a < std::min(2 * at[0] + 2, fine.dims[0]); ++a)
                        exact = merged(exact, fine.at(a, b, c));
        }
        publish(r.blocks[i], exact);
        at = at >> 1;
    }
}

openvdb::Coord BrickField::levelDims(int level) const {
    return level == 0 ? macroDims() : level == 1 ? bricks_ : coarse_[level - 2].dims;
}

BrickField::Copies BrickField::copies() const {
    Copies view;
    constexpr double kIndexLimit = 2147483647.0;
    if (!copy_ || double(copies_.size()) > kIndexLimit || double(slot_.size()) > kIndexLimit ||
        double(macro_.size()) * 5.0 > kIndexLimit ||
        double(std::max({bricks_[0], bricks_[1], bricks_[2]})) * kBrick * 2.0 > kIndexLimit)
        return view;
    view.copies = &copies_[0];
    view.slots = &slot_[0];
    static_assert(sizeof(Block) == 5 * sizeof(float) && offsetof(Block, hi) == sizeof(float));
    view.macrocells = reinterpret_cast<const float*>(&macro_[0]);
    for (int a = 0; a < 3; ++a) view.origin[a] = origin_[a], view.bricks[a] = bricks_[a];
    return view;
}

void BrickField::samplesAlong(CpuPath path, const openvdb::Vec3d& o, const openvdb::Vec3d& d,
                              const double (&t)[kBatch], int count, float (&values)[kBatch]) const {
    if (path == CpuPath::Avx512) {
        const Copies view = copies();
        if (view.copies) return samplesInLanes(view, o, d, t, count, values);
    }
    for (int k = 0; k < count; ++k) values[k] = sample(o + d * t[k]);
}

std::size_t BrickField::bytes() const {
    std::size_t blocks = macro_.size() + brickRanges_.size(), counts = 0;
    for (const Ranges& level : coarse_)
        blocks += level.blocks.size(), counts += level.pending.size() + level.visits.size();
    return (slot_.size() + gradientBricks_) * sizeof(std::uint32_t) + constants_.size() * sizeof(float) +
           counts + records_.size() * sizeof(Record) + blocks * sizeof(Block) +
           copies_.size() * sizeof(float) + gradientCount_ * kStoredSamples * sizeof(openvdb::Vec3f);
}

void BrickField::cornersOutside(int i, int j, int k, float c[8]) const {
    for (int n = 0; n < 8; ++n) c[n] = voxel(i + (n & 1), j + ((n >> 1) & 1), k + ((n >> 2) & 1));
}

openvdb::Vec3d BrickField::gradient(const openvdb::Vec3d& pIS) const {
    if (!gradientSlot_) return sampledGradient(pIS);
    const double fx0 = std::floor(pIS[0]), fy0 = std::floor(pIS[1]), fz0 = std::floor(pIS[2]);
    const int x = int(fx0) - origin_[0], y = int(fy0) - origin_[1], z = int(fz0) - origin_[2];
    if (static_cast<unsigned>(x) >= static_cast<unsigned>(bricks_[0] * kBrick) ||
        static_cast<unsigned>(y) >= static_cast<unsigned>(bricks_[1] * kBrick) ||
        static_cast<unsigned>(z) >= static_cast<unsigned>(bricks_[2] * kBrick))
        return sampledGradient(pIS);
    const std::size_t brick = (std::size_t(z >> 3) * bricks_[1] + (y >> 3)) * bricks_[0] + (x >> 3);
    std::uint32_t slot = gradientSlot_[brick].load(std::memory_order_acquire);
    if (slot == kFlat) return openvdb::Vec3d(0.0);
    if (slot >= kGradientBuilding) [[unlikely]]
        slot = buildGradientOf(brick);
    const openvdb::Vec3f* g =
        gradientsAt(slot) + copyIndex(x & 7, y & 7, z & 7);
    constexpr int sx = kStored * kStored, sy = kStored;
    const float fx = float(pIS[0] - fx0), fy = float(pIS[1] - fy0), fz = float(pIS[2] - fz0);
    openvdb::Vec3d out;
    for (int a = 0; a < 3; ++a) {
        const float c[8] = {g[0][a], g[sx][a],     g[sy][a],     g[sx + sy][a],
                            g[1][a], g[sx + 1][a], g[sy + 1][a], g[sx + sy + 1][a]};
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
                auto recordAt = [&](std::size_t brick) {
                    return slot_[brick] ? slot_[brick] : regionRecord(brick);
                };
                const std::uint32_t own = recordAt(brickIndex(a, b, c));
                bool flat = own < constantRecords_;
                for (int m = 0; m < 27 && flat; ++m) {
                    const int na = a + m % 3 - 1, nb = b + (m / 3) % 3 - 1, nc = c + m / 9 - 1;
                    const bool inside = na >= 0 && nb >= 0 && nc >= 0 && na < bricks_[0] && nb < bricks_[1] &&
                                        nc < bricks_[2];
                    flat =
                        inside ? recordAt(brickIndex(na, nb, nc)) == own : constants_[own - 1] == background_;
                }
                if (!flat) slots[brickIndex(a, b, c)] = next++;
            }
    // The gradients are counted against maxBytes as they are worked out (buildGradientOf).
    const double index = double(bytes()) + double(n) * sizeof(std::uint32_t);
    if (index > double(maxBytes)) throw tooBig(index);
    gradientBudget_ = std::size_t(double(maxBytes) - index);
    // Each brick takes the next place when it is worked out, in chunks allocated as they are
    // reached: the memory (and the address space: ulimit -v) grows with the bricks the rays reach.
    gradientCount_ = next;
    gradientChunks_ = std::make_unique<std::atomic<openvdb::Vec3f*>[]>((next + kGradientChunk - 1) / kGradientChunk);
    gradientSlot_ = std::make_unique<std::atomic<std::uint32_t>[]>(n);
    for (std::size_t i = 0; i < n; ++i) gradientSlot_[i].store(slots[i] == kFlat ? kFlat : kGradientPending);
    gradientBricks_ = n;
}

std::uint32_t BrickField::buildGradientOf(std::size_t brick) const {
    std::atomic<std::uint32_t>& slot = gradientSlot_[brick];
    for (std::uint32_t seen = slot.load(std::memory_order_acquire);; seen = slot.load(std::memory_order_acquire)) {
        if (seen < kGradientBuilding) return seen;  // built meanwhile
        if (seen == kGradientPending &&
            slot.compare_exchange_weak(seen, kGradientBuilding, std::memory_order_acquire))
            break;
        std::this_thread::yield();  // another thread is building it
    }
    const std::uint32_t place = nextGradient_.fetch_add(1, std::memory_order_relaxed);
    try {
        std::atomic<openvdb::Vec3f*>& chunk = gradientChunks_[place / kGradientChunk];
        if (!chunk.load(std::memory_order_acquire)) {
            constexpr std::size_t kChunkBytes = std::size_t(kGradientChunk) * kStoredSamples * sizeof(openvdb::Vec3f);
            if ((place / kGradientChunk + 1) * kChunkBytes > gradientBudget_)
                throw std::length_error("the render index of " + std::to_string(dims_[0]) + "x" +
                                        std::to_string(dims_[1]) + "x" + std::to_string(dims_[2]) +
                                        " voxels with the gradients its rays reach would need more than " +
                                        std::to_string(gradientBudget_ >> 20) + " MiB");
            auto fresh = std::make_unique<openvdb::Vec3f[]>(std::size_t(kGradientChunk) * kStoredSamples);
            openvdb::Vec3f* none = nullptr;
            if (chunk.compare_exchange_strong(none, fresh.get(), std::memory_order_acq_rel)) fresh.release();
        }
        openvdb::Vec3f* g = gradientsAt(place);
        const openvdb::Coord o = origin_ + times(brickCoord(brick), kBrick);
        for (int x = 0; x < kStored; ++x)
            for (int y = 0; y < kStored; ++y)
                for (int z = 0; z < kStored; ++z) {
                    const int i = o[0] + x, j = o[1] + y, k = o[2] + z;
                    g[copyIndex(x, y, z)] = openvdb::Vec3f(0.5f * (voxel(i + 1, j, k) - voxel(i - 1, j, k)),
                                                           0.5f * (voxel(i, j + 1, k) - voxel(i, j - 1, k)),
                                                           0.5f * (voxel(i, j, k + 1) - voxel(i, j, k - 1)));
                }
    } catch (...) {
        slot.store(kGradientPending, std::memory_order_release);  // a corrupt leaf: the next lookup says so again
        throw;
    }
    slot.store(place, std::memory_order_release);
    return place;
}

openvdb::Vec3d BrickField::sampledGradient(const openvdb::Vec3d& pIS) const {
    // The six samples at pIS +- one voxel share their fractional position, so their weights.
    const double fx0 = std::floor(pIS[0]), fy0 = std::floor(pIS[1]), fz0 = std::floor(pIS[2]);
    const float f[3] = {static_cast<float>(pIS[0] - fx0), static_cast<float>(pIS[1] - fy0),
                        static_cast<float>(pIS[2] - fz0)};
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
