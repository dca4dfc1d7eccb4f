#pragma once
// The render-side index of a float grid: bricks of 8^3 trilinear cells aligned with the grid's
// leaves, and a pyramid of min/max value ranges for empty-space skipping. What it holds grows
// with the grid's content - its leaves and the bricks next to them - and only by 4 bytes a brick
// (8^3 voxels) with its bounding box:
//
// - each brick has a record number; every constant brick of one value shares one record;
// - a brick with a leaf among its sources has its own record: the 8 leaves or constants whose
//   values its cells' corners read (its own position and the next one along x, y and z), and
//   the ranges of its 2^3 macrocells (4^3 cells);
// - ranges of 32^3 cells and up are dense over the box: a byte and a half per 4096 voxels;
// - where they take at most kCopyBytes, each record also keeps its brick's 9^3 samples, so that
//   a cell's 8 corners are one address and fixed offsets: the small volumes of most scenes
//   render a fifth faster so (docs/performance.md). Larger ones read the grid's leaves in place.
//
// A lookup never branches on a brick's kind: a constant source is read through an offset mask
// of 0. The construction reads only the grid's topology, in parallel, by its lower internal
// nodes (regions of 16^3 bricks): a region without leaves near it costs no more than its
// bricks' numbers. A brick's record - its sources' values, copy and ranges - is built when a
// lookup first reaches it, on the thread that does (its slot holds a pending bit until then,
// and it takes the next record number then: the records' memory fills from the front, on
// huge pages), so a render reads and decompresses only the leaves its rays reach. Ranges of 32^3
// cells and up start as "anything" over bricks not yet built and take their exact values once
// all of theirs are. The field keeps the grid (its topology) alive, and reads leaf values from
// the volume's deferred leaves (volume/DeferredLeaves.h) where it has them, else from the
// grid's leaves: the grid must not change while the field lives.
//
// Coordinates are the grid's index space: voxel (i, j, k) has its value at (i, j, k) exactly,
// trilinear cells span [i, i+1] x [j, j+1] x [k, k+1]. Outside the bricks the value is the
// grid's background.

#include "volume/DeferredLeaves.h"
#include "util/CpuPath.h"
#include "util/HugePages.h"
#include "util/LazyArray.h"

#include <openvdb/openvdb.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <memory>
#include <stdexcept>
#include <vector>

namespace volt {

class BrickField {
private:
    /// A brick's sources: for each of o + 8 * {0,1}^3, indexed dx | dy << 1 | dz << 2, the address
    /// of a leaf's 512 values (x slowest, z fastest), or of one constant with the low bit set:
    /// an offset into it is masked to 0. One cache line a record.
    struct alignas(64) Record {
        std::uintptr_t source[8];
        static std::uintptr_t leaf(const float* values) { return reinterpret_cast<std::uintptr_t>(values); }
        static std::uintptr_t constant(const float* value) {
            return reinterpret_cast<std::uintptr_t>(value) | 1;
        }
        /// The offsets a source's values answer to: 511 for a leaf, 0 for a constant.
        static int mask(std::uintptr_t s) { return static_cast<int>((s & 1) - 1) & 511; }
        static const float* values(std::uintptr_t s) {
            return reinterpret_cast<const float*>(s & ~std::uintptr_t(1));
        }
        float at(int n, int offset) const { return values(source[n])[offset & mask(source[n])]; }
    };

public:
    static constexpr int kBrick = 8;            ///< cells per brick edge (a leaf's width)
    static constexpr int kMacroSize = 4;        ///< cells per macrocell edge
    static constexpr int kRegion = 16;          ///< bricks per region edge (a lower internal node's width)
    static constexpr int kStored = kBrick + 1;  ///< samples per brick edge, with the next brick's first
    static constexpr std::size_t kStoredSamples = kStored * kStored * kStored;
    static constexpr std::size_t kCopyBytes = std::size_t(64) << 20;  ///< the most the copies take by default

    /// Throws std::length_error when the index would take more than maxBytes. The bricks' 9^3
    /// copies are kept where they take at most copyBytes (0: always read the leaves in place).
    /// Leaf values come from deferred where given (the grid's leaves are then never read). A
    /// lookup that builds a record throws VolumeError where deferred finds a leaf corrupt.
    BrickField(openvdb::FloatGrid::ConstPtr grid, std::size_t maxBytes, std::size_t copyBytes = kCopyBytes,
               std::shared_ptr<const DeferredLeaves> deferred = {});
    ~BrickField();
    /// Whether the bricks are copies.
    bool copied() const { return copy_; }
    /// The grid it indexes (its topology: with deferred leaves, their values may not be read).
    const openvdb::FloatGrid& grid() const { return *grid_; }

    float background() const { return background_; }
    /// Box of the samples that matter (the active voxels and one more around them), in index
    /// space: [lo, lo + dims - 1].
    const openvdb::Coord& lo() const { return lo_; }
    const openvdb::Coord& dims() const { return dims_; }
    /// Index-space origin of brick (0, 0, 0) and of macrocell (0, 0, 0).
    const openvdb::Coord& origin() const { return origin_; }
    /// Bytes the index may take once every record is built (the grid's own leaves not counted).
    std::size_t bytes() const;

    /// The stored value at index coordinates.
    [[gnu::always_inline]] inline float voxel(int i, int j, int k) const;
    /// The 8 values at the corners of the trilinear cell with lowest corner (i, j, k), x fastest.
    [[gnu::always_inline]] inline void corners(int i, int j, int k, float c[8]) const;
    /// Trilinear interpolation at an index-space point.
    [[gnu::always_inline]] inline float sample(const openvdb::Vec3d& pIS) const;
    /// values[k] = sample(o + d * t[k]) for the first count of a batch: in AVX-512 lanes on that
    /// path where the bricks are copied (render/BatchLanes.cpp), the same bits on every path.
    /// Entries of t past count are read (any finite or not) and values there are anything.
    static constexpr int kBatch = 16;
    void samplesAlong(CpuPath path, const openvdb::Vec3d& o, const openvdb::Vec3d& d, const double (&t)[kBatch],
                      int count, float (&values)[kBatch]) const;
    void samplesAlong(const openvdb::Vec3d& o, const openvdb::Vec3d& d, const double (&t)[kBatch], int count,
                      float (&values)[kBatch]) const {
        samplesAlong(cpuPath(), o, d, t, count, values);
    }
    /// What a vector kernel reads to sample the bricks' copies in lanes as sample() does
    /// (render/IsosurfaceLanes.cpp): brick (a, b, c)'s slot is slots[(c * bricks[1] + b) *
    /// bricks[0] + a], and a slot s with s - 1 < kReady is the record whose 9^3 samples are at
    /// copies + s * kStoredSamples; any other slot, and any cell outside [origin, origin + 8 *
    /// bricks), is sample()'s to resolve; that record's 8 macrocells are Blocks (lo, hi, slope:
    /// 5 floats each, x fastest) at macrocells + 40 s. Null copies where the bricks are not
    /// copied, or where their indices would not fit 32 bits.
    struct Copies {
        const float* copies = nullptr;
        const std::uint32_t* slots = nullptr;
        const float* macrocells = nullptr;
        int origin[3] = {}, bricks[3] = {};
    };
    static constexpr std::uint32_t kReady = (std::uint32_t(1) << 30) - 1;
    Copies copies() const;
    /// Central differences of the trilinear field (= trilinear interpolation of the voxels'
    /// central-difference gradients), so that normals are continuous across cells.
    openvdb::Vec3d gradient(const openvdb::Vec3d& pIS) const;
    /// Keeps every brick's voxel gradients (central differences, 3 floats a sample) so that
    /// gradient() becomes one trilinear lookup instead of six: composite shading asks for it at
    /// every sample. A brick's are worked out when a lookup first reaches it (so from the leaves
    /// the rays reach); bricks whose gradient is zero throughout store nothing. Throws
    /// std::length_error when the index alone would take more than maxBytes; a lookup throws it
    /// where the gradients the rays have reached would take more.
    void buildGradients(std::size_t maxBytes);

    /// The value range of a block of cells, for empty-space skipping. One record a block, so that
    /// a ray's step touches one cache line.
    struct Block {
        float lo, hi;
        /// Macrocells only: bounds on the trilinear field's partial derivatives in the block, in
        /// value per voxel (the largest difference between neighbouring samples along an axis
        /// bounds that partial derivative). Along a direction d the field changes by at most
        /// alongRay(d) per unit, so no crossing of an isovalue lies nearer than
        /// |value - iso| / alongRay(d): a march may stride that far.
        float slope[3];
        float alongRay(const openvdb::Vec3d& absD) const {
            return float(absD[0] * slope[0] + absD[1] * slope[1] + absD[2] * slope[2]);
        }
    };
    /// Levels of blocks, finest first: macrocells of kMacroSize^3 cells (level 0), bricks
    /// (level 1), then blocks of 32^3, 64^3, ... cells up to one block for the whole field, so
    /// that a ray passes over large empty regions in one step (render/MacrocellWalk.h). Block
    /// (a, b, c) of a level covers the cells with lowest corners in origin + [a*size, (a+1)*size)
    /// and so on; its range is over all their corners.
    int levelCount() const { return 2 + static_cast<int>(coarse_.size()); }
    /// Cells per block edge at a level: kMacroSize << shift(level).
    int shift(int level) const { return level < 2 ? level : level + 1; }
    openvdb::Coord levelDims(int level) const;
    const Block& block(int level, int a, int b, int c) const {
        if (level == 0) return macrocell(a, b, c);
        if (level == 1) return brickRanges_[recordOf(a, b, c)];
        const Block& coarse = coarse_[level - 2].at(a, b, c);
        if (level == 2 && coarse.hi == std::numeric_limits<float>::infinity()) [[unlikely]]
            visitPending(a, b, c);
        return coarse;
    }
    /// Level 0, which the walks read at every step: macrocell (a, b, c) is
    /// macrocellOf(brickIndex(a >> 1, b >> 1, c >> 1), a & 1 | (b & 1) << 1 | (c & 1) << 2), so that
    /// a walk can step the brick's index as it steps the macrocell.
    [[gnu::always_inline]] const Block& macrocell(int a, int b, int c) const {
        return macrocellOf(brickIndex(a >> 1, b >> 1, c >> 1), (a & 1) | (b & 1) << 1 | (c & 1) << 2);
    }
    std::size_t brickIndex(int a, int b, int c) const {
        return (static_cast<std::size_t>(c) * bricks_[1] + b) * bricks_[0] + a;
    }
    [[gnu::always_inline]] const Block& macrocellOf(std::size_t brick, int sub) const {
        return macro_[std::size_t(recordOf(brick)) * 8 + sub];
    }
    openvdb::Coord macroDims() const {
        return openvdb::Coord(bricks_[0] * 2, bricks_[1] * 2, bricks_[2] * 2);
    }

private:
    /// Dense blocks over the box, and how many of each block's parts (bricks for the first
    /// level, blocks below for the others) are not yet exact: a block with any is "anything".
    struct Ranges {
        openvdb::Coord dims;
        std::vector<Block> blocks;
        std::vector<std::uint8_t> pending;
        std::vector<std::uint8_t> visits;  ///< level 2: walks that reached the block while pending
        std::size_t index(int a, int b, int c) const {
            return (static_cast<std::size_t>(c) * dims[1] + b) * dims[0] + a;
        }
        const Block& at(int a, int b, int c) const { return blocks[index(a, b, c)]; }
    };
    static constexpr std::uint32_t kPending = std::uint32_t(1) << 31;   ///< a slot's record is not built yet
    static constexpr std::uint32_t kBuilding = std::uint32_t(1) << 30;  ///< and a thread is building it
    static_assert(kReady == kBuilding - 1);
    /// A brick's record: built first where it is pending, looked up in its region where its
    /// slot is still 0. (One compare finds both: records are in [1, kBuilding).)
    [[gnu::always_inline]] std::uint32_t recordOf(std::size_t brick) const {
        const std::uint32_t s = std::atomic_ref<std::uint32_t>(slot_[brick]).load(std::memory_order_acquire);
        if (s - 1u >= kBuilding - 1u) [[unlikely]]
            return resolve(brick);
        return s;
    }
    [[gnu::always_inline]] std::uint32_t recordOf(int a, int b, int c) const {
        return recordOf(brickIndex(a, b, c));
    }
    /// recordOf() for a slot of 0 or pending.
    std::uint32_t resolve(std::size_t brick) const;
    /// Brick (a, b, c) of a brick index.
    openvdb::Coord brickCoord(std::size_t brick) const;
    /// f(brick index) for each brick of block (a, b, c) of level 2.
    template <typename F>
    void forBricksOfBlock(int a, int b, int c, F f) const;
    /// The record of the constant region a brick is in, or 0 where the region is mixed.
    std::uint32_t regionRecord(std::size_t brick) const;
    /// Builds a pending brick's record (or waits for the thread building it) and returns it.
    std::uint32_t build(std::size_t brick) const;
    /// The record's sources, samples and ranges.
    void fill(std::uint32_t record, std::size_t brick) const;
    /// The coarse blocks over a brick just built that have no other part pending become exact.
    void refine(std::size_t brick) const;
    /// A walk reached block (a, b, c) of level 2 while it is still "anything": the second time
    /// with at most kBuildPending of its bricks pending, those are built, so that rays that keep
    /// coming (a large image, or the next frame) may pass over it, while a few rays build only
    /// the bricks they reach. (Building every block reached twice read a fifth more leaves of a
    /// 2048-voxel level set, its far side, and took 6-9% longer: docs/performance.md.)
    void visitPending(int a, int b, int c) const;
    static constexpr int kBuildPending = 16;  ///< of a block's 64 bricks
    /// A leaf's 512 values: child n of a lower internal node. With copies of deferred leaves,
    /// also its number in `leaf`, to hand to copied() once the brick's copy is made.
    const float* leafValues(const DeferredLeaves::Lower& node, openvdb::Index n, std::size_t& leaf) const;
    /// With copies of deferred leaves: one more brick that reads the leaf at brick position p
    /// (relative to origin) has its copy; the last of them lets the leaf's values go.
    void copiedFrom(std::size_t leaf, const openvdb::Coord& p) const;
    struct LeafCache;
    std::unique_ptr<LeafCache> leafCache_;  ///< with copies of deferred leaves: the leaves being copied
    /// The record of the shared constant with these bits.
    std::uint32_t constantRecord(float value) const;
    /// The trilinear interpolant of corners c (x fastest) at fractions (fx, fy, fz) of the cell.
    static float trilinear(const float c[8], float fx, float fy, float fz);
    /// The sample at brick-local (x, y, z) in [0, 8]^3 of a record, and its place in a copy.
    static float sampleOf(const Record& r, int x, int y, int z) {
        return r.at((x >> 3) | (y >> 3) << 1 | (z >> 3) << 2, ((x & 7) << 6) | ((y & 7) << 3) | (z & 7));
    }
    static constexpr int copyIndex(int x, int y, int z) { return (x * kStored + y) * kStored + z; }
    /// samplesAlong() in lanes, from the copies' view.
    void samplesInLanes(const Copies& view, const openvdb::Vec3d& o, const openvdb::Vec3d& d, const double* t,
                        int count, float* values) const;
    static constexpr int kPerBlock = 4;  ///< bricks per edge of a block of level 2
    // The constructor's phases, in order (BrickField.cpp): what the regions and bricks hold,
    // then the records of the shared constants, then every brick's number.
    struct Survey;
    /// The error for an index that would need `bytes`.
    std::length_error tooBig(double bytes) const;
    /// Which regions are one constant (regionValue), and of the others which bricks have content.
    void surveyRegions(Survey& survey);
    /// The shared constants' records, and the arrays records fill; throws when they would not fit.
    void allocateRecords(Survey& survey, double denseBytes, std::size_t maxBytes, std::size_t copyBytes);
    /// Every brick's number in a mixed region and each constant region's record.
    /// Every brick's number in a mixed region and each constant region's record, and the first
    /// coarse level's blocks (dims set, blocks kEmpty and counts 0 on the way in).
    void numberBricks(const Survey& survey, Ranges& first);
    /// The coarse levels from the first.
    void buildCoarseLevels(Ranges first);
    /// corners() of a cell at or past the bricks' far faces, voxel by voxel (not inline: rare).
    void cornersOutside(int i, int j, int k, float c[8]) const;
    /// gradient() from the samples: six trilinear lookups.
    openvdb::Vec3d sampledGradient(const openvdb::Vec3d& pIS) const;

    openvdb::FloatGrid::ConstPtr grid_;               ///< whose topology says where a brick's sources are
    std::shared_ptr<const DeferredLeaves> deferred_;  ///< where the leaves' values are, or none: in the grid
    openvdb::Coord lo_, dims_, origin_, bricks_;
    float background_ = 0.0f;
    bool copy_ = false;
    LazyArray<std::uint32_t>
        slot_;  ///< each brick's record, x fastest; kPending until built, 0 until looked up
    mutable std::atomic<std::uint32_t> nextRecord_{0};  ///< the number the next brick built takes
    openvdb::Coord regionDims_;
    std::vector<std::uint32_t> regionRecord_;  ///< each region's constant record, or 0 where mixed
    std::uint32_t constantRecords_ = 0;        ///< records 1 to this - 1 are the shared constant ones
    std::vector<float>
        constants_;  ///< their values (in the order of their bits), which their sources point at
    // Per record, written when it is built (untouched memory until then), from the front:
    LazyArray<Record> records_;  ///< none with copies
    LazyArray<Block> macro_;     ///< 8 a record, x fastest
    LazyArray<Block> brickRanges_;
    LazyArray<float> copies_;                                  ///< none, or 9^3 a record, x slowest
    mutable std::vector<Ranges> coarse_;                       ///< levels 2 and up
    static constexpr std::uint32_t kFlat = ~std::uint32_t(0);  ///< a brick whose gradient is zero
    /// Per brick, after buildGradients(): where its gradients are, kFlat, or not yet worked out.
    std::unique_ptr<std::atomic<std::uint32_t>[]> gradientSlot_;
    std::size_t gradientBricks_ = 0;
    static constexpr std::uint32_t kGradientPending = ~std::uint32_t(1), kGradientBuilding = ~std::uint32_t(2);
    mutable std::atomic<std::uint32_t> nextGradient_{0};  ///< the place the next brick worked out takes
    /// Works out a brick's gradients (or waits for the thread that does) and returns their place.
    std::uint32_t buildGradientOf(std::size_t brick) const;
    static constexpr std::uint32_t kGradientChunk = 256;  ///< bricks' gradients an allocation (2.2 MB)
    std::size_t gradientCount_ = 0;                       ///< bricks with gradients (not flat)
    std::size_t gradientBudget_ = 0;                      ///< the bytes their chunks may take
    /// Their 9^3 gradients a brick (x fastest), kGradientChunk bricks a chunk, each chunk
    /// allocated when a brick first takes a place in it.
    std::unique_ptr<std::atomic<openvdb::Vec3f*>[]> gradientChunks_;
    openvdb::Vec3f* gradientsAt(std::uint32_t place) const {
        return gradientChunks_[place / kGradientChunk].load(std::memory_order_acquire) +
               std::size_t(place % kGradientChunk) * kStoredSamples;
    }
};

// Inline: the isosurface search calls these in its innermost loops.
inline void BrickField::corners(int i, int j, int k, float c[8]) const {
    const int x = i - origin_[0], y = j - origin_[1], z = k - origin_[2];
    if (static_cast<unsigned>(x) < static_cast<unsigned>(bricks_[0] * kBrick) &&
        static_cast<unsigned>(y) < static_cast<unsigned>(bricks_[1] * kBrick) &&
        static_cast<unsigned>(z) < static_cast<unsigned>(bricks_[2] * kBrick)) {
        const std::uint32_t record = recordOf(x >> 3, y >> 3, z >> 3);
        const int lx = x & 7, ly = y & 7, lz = z & 7;
        if (copy_) {
            const float* s = &copies_[std::size_t(record) * kStoredSamples + copyIndex(lx, ly, lz)];
            constexpr int sx = kStored * kStored, sy = kStored;
            c[0] = s[0], c[1] = s[sx], c[2] = s[sy], c[3] = s[sx + sy];
            c[4] = s[1], c[5] = s[sx + 1], c[6] = s[sy + 1], c[7] = s[sx + sy + 1];
            return;
        }
        const Record& r = records_[record];
        if ((lx | ly | lz) < 7) {  // all 8 in the brick's own source: 7 cells of 8 along each axis
            const float* s = Record::values(r.source[0]);
            const int m = Record::mask(r.source[0]), o = ((lx << 6) | (ly << 3) | lz) & m;
            c[0] = s[o], c[1] = s[o + (64 & m)], c[2] = s[o + (8 & m)], c[3] = s[o + (72 & m)];
            c[4] = s[o + (1 & m)], c[5] = s[o + (65 & m)], c[6] = s[o + (9 & m)], c[7] = s[o + (73 & m)];
            return;
        }
        // Each axis: the cell's lower corner in this brick, the upper one here or (at 7) in the
        // next source along that axis.
        const int sx = (lx + 1) >> 3, sy = ((ly + 1) >> 3) << 1, sz = ((lz + 1) >> 3) << 2;
        const int x0 = lx << 6, x1 = ((lx + 1) & 7) << 6, y0 = ly << 3, y1 = ((ly + 1) & 7) << 3, z0 = lz,
                  z1 = (lz + 1) & 7;
        c[0] = r.at(0, x0 | y0 | z0), c[1] = r.at(sx, x1 | y0 | z0);
        c[2] = r.at(sy, x0 | y1 | z0), c[3] = r.at(sx | sy, x1 | y1 | z0);
        c[4] = r.at(sz, x0 | y0 | z1), c[5] = r.at(sx | sz, x1 | y0 | z1);
        c[6] = r.at(sy | sz, x0 | y1 | z1), c[7] = r.at(sx | sy | sz, x1 | y1 | z1);
    } else {
        cornersOutside(i, j, k, c);
    }
}
inline float BrickField::voxel(int i, int j, int k) const {
    // Brick-local; the last sample of each axis is the first of the next brick's position.
    const int x = i - origin_[0], y = j - origin_[1], z = k - origin_[2];
    if (x < 0 || y < 0 || z < 0 || x > bricks_[0] * kBrick || y > bricks_[1] * kBrick ||
        z > bricks_[2] * kBrick)
        return background_;
    const int a = std::min(x >> 3, bricks_[0] - 1), b = std::min(y >> 3, bricks_[1] - 1),
              c = std::min(z >> 3, bricks_[2] - 1);
    const std::uint32_t record = recordOf(a, b, c);
    const int lx = x - a * kBrick, ly = y - b * kBrick, lz = z - c * kBrick;
    return copy_ ? copies_[std::size_t(record) * kStoredSamples + copyIndex(lx, ly, lz)]
                 : sampleOf(records_[record], lx, ly, lz);
}

inline float BrickField::trilinear(const float c[8], float fx, float fy, float fz) {
    // A weighted sum, not three nested lerps: the weights are ready before the corners are
    // loaded, which shortens the wait of the isosurface march at every sample. (The weights sum
    // to 1 only to rounding, so a constant cell gives its value to a few ulps.)
    const float gx = 1.0f - fx, gy = 1.0f - fy, gz = 1.0f - fz;
    const float w00 = gy * gz, w10 = fy * gz, w01 = gy * fz, w11 = fy * fz;
    return ((c[0] * gx + c[1] * fx) * w00 + (c[2] * gx + c[3] * fx) * w10) +
           ((c[4] * gx + c[5] * fx) * w01 + (c[6] * gx + c[7] * fx) * w11);
}
inline float BrickField::sample(const openvdb::Vec3d& pIS) const {
    // The cell by rounding p - 0.5 to nearest with the 1.5 * 2^52 trick, which leaves the integer
    // in the low bits and costs no float-to-int conversion before the fractions. A point on a
    // face may fall in either cell; both give the same value.
    constexpr double kRound = 6755399441055744.0;
    int cell[3];
    float f[3];
    for (int a = 0; a < 3; ++a) {
        const double r = (pIS[a] - 0.5) + kRound;
        std::int64_t bits;
        std::memcpy(&bits, &r, sizeof bits);
        cell[a] = static_cast<int>(bits);
        f[a] = static_cast<float>(pIS[a] - (r - kRound));
    }
    float c[8];
    corners(cell[0], cell[1], cell[2], c);
    return trilinear(c, f[0], f[1], f[2]);
}

}  // namespace volt
