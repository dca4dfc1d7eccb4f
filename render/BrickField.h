#pragma once
// The render-side copy of a float grid: bricks of 8^3 trilinear cells aligned with the grid's
// leaves, each stored as its 9^3 corner samples so that any cell's 8 corners lie in one brick,
// and a min/max macrocell grid (4^3 cells) under a pyramid of coarser ranges for empty-space
// skipping. Bricks the grid holds as tiles, constant over their cells, all share one stored
// brick per distinct value: a sparse level set costs only its narrow band, and a lookup never
// branches on the brick's kind.
// Built once per volume so that the inner loops never walk an OpenVDB tree.
//
// Coordinates are the grid's index space: voxel (i, j, k) has its value at (i, j, k) exactly,
// trilinear cells span [i, i+1] x [j, j+1] x [k, k+1]. Outside the bricks the value is the
// grid's background.

#include "volume/HugePages.h"

#include <openvdb/openvdb.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

namespace volt {

class BrickField {
public:
    static constexpr int kBrick = 8;       ///< cells per brick edge (a leaf's width)
    static constexpr int kMacroSize = 4;   ///< cells per macrocell edge
    static constexpr int kStored = kBrick + 1;  ///< samples per stored brick edge
    static constexpr std::size_t kStoredSamples = kStored * kStored * kStored;

    /// Throws std::length_error when the copy would take more than maxBytes.
    BrickField(const openvdb::FloatGrid& grid, std::size_t maxBytes);

    float background() const { return background_; }
    /// Box of the samples that matter (the active voxels and one more around them), in index
    /// space: [lo, lo + dims - 1].
    const openvdb::Coord& lo() const { return lo_; }
    const openvdb::Coord& dims() const { return dims_; }
    /// Index-space origin of brick (0, 0, 0) and of macrocell (0, 0, 0).
    const openvdb::Coord& origin() const { return origin_; }
    /// Bytes held by the copy.
    std::size_t bytes() const;

    /// The stored value at index coordinates.
    float voxel(int i, int j, int k) const;
    /// The 8 values at the corners of the trilinear cell with lowest corner (i, j, k), x fastest.
    void corners(int i, int j, int k, float c[8]) const;
    /// Trilinear interpolation at an index-space point.
    float sample(const openvdb::Vec3d& pIS) const;
    /// Central differences of the trilinear field (= trilinear interpolation of the voxels'
    /// central-difference gradients), so that normals are continuous across cells.
    openvdb::Vec3d gradient(const openvdb::Vec3d& pIS) const;
    /// Stores every brick's voxel gradients (central differences, 3 floats a sample) so that
    /// gradient() becomes one trilinear lookup instead of six: composite shading asks for it at
    /// every sample. Bricks whose gradient is zero throughout store nothing. Throws
    /// std::length_error when the copy would then take more than maxBytes.
    void buildGradients(std::size_t maxBytes);

    /// The value range of each block of cells, for empty-space skipping: block (a, b, c) covers
    /// the cells with lowest corners in origin + [a*size, (a+1)*size) and so on; its range is
    /// over all their corners. One record a block, so that a ray's step touches one cache line.
    struct Block {
        float lo, hi;
        /// Macrocells only: a bound on the length of the trilinear field's gradient in the block,
        /// in value per voxel (the largest difference between neighbouring samples along each
        /// axis bounds that partial derivative): no crossing of an isovalue lies nearer than
        /// |value - iso| / slope, so a march may stride that far.
        float slope;
    };
    struct Ranges {
        int size = 0;  ///< cells per block edge
        openvdb::Coord dims;
        std::vector<Block> blocks;
        std::size_t index(int a, int b, int c) const { return (static_cast<std::size_t>(c) * dims[1] + b) * dims[0] + a; }
        const Block& at(int a, int b, int c) const { return blocks[index(a, b, c)]; }
        /// The block of a walk's cell, clamped: a point on the box's far faces belongs to the last.
        const Block& containing(const openvdb::Coord& c) const {
            return at(std::clamp(c[0], 0, dims[0] - 1), std::clamp(c[1], 0, dims[1] - 1), std::clamp(c[2], 0, dims[2] - 1));
        }
    };
    /// Macrocells of kMacroSize^3 cells, then coarser and coarser blocks of 2^3 of the level
    /// below, up to one block for the whole field: levels()[k] has blocks of kMacroSize << k
    /// cells, so that a ray passes over large empty regions in one step (render/MacrocellWalk.h).
    const std::vector<Ranges>& levels() const { return levels_; }
    const Ranges& macrocells() const { return levels_.front(); }

private:
    std::size_t brickIndex(int a, int b, int c) const {
        return (static_cast<std::size_t>(c) * bricks_[1] + b) * bricks_[0] + a;
    }
    static constexpr int storedIndex(int x, int y, int z) { return (z * kStored + y) * kStored + x; }
    /// The trilinear interpolant of corners c (x fastest) at fractions (fx, fy, fz) of the cell.
    static float trilinear(const float c[8], float fx, float fy, float fz);
    /// The first stored sample of the brick holding cell (x, y, z) (brick-local coordinates
    /// x, y, z in [0, 8 * bricks)), and the cell's offset in it.
    const float* brickOf(int x, int y, int z, int& offset) const {
        const int a = x >> 3, b = y >> 3, c = z >> 3;
        offset = storedIndex(x & 7, y & 7, z & 7);
        return &samples_[slot_[brickIndex(a, b, c)] * kStoredSamples];
    }
    void buildRanges();
    /// gradient() from the samples: six trilinear lookups.
    openvdb::Vec3d sampledGradient(const openvdb::Vec3d& pIS) const;

    openvdb::Coord lo_, dims_, origin_, bricks_;
    float background_ = 0.0f;
    std::vector<std::uint32_t> slot_;  ///< per brick: its stored brick in samples_
    std::uint32_t storedBricks_ = 0;   ///< slots below this hold varying bricks, the rest shared constants
    std::vector<float, HugePageAllocator<float>> samples_;  ///< stored bricks, 9^3 samples each, x fastest
    static constexpr std::uint32_t kFlat = ~std::uint32_t(0);  ///< a brick whose gradient is zero
    std::vector<std::uint32_t> gradientSlot_;  ///< per brick, after buildGradients(): its gradients, or kFlat
    std::vector<openvdb::Vec3f, HugePageAllocator<openvdb::Vec3f>> gradients_;  ///< 9^3 a brick, as samples_
    std::vector<Ranges> levels_;
};

// Inline: the isosurface search calls these in its innermost loops.
inline void BrickField::corners(int i, int j, int k, float c[8]) const {
    const int x = i - origin_[0], y = j - origin_[1], z = k - origin_[2];
    if (static_cast<unsigned>(x) < static_cast<unsigned>(bricks_[0] * kBrick) &&
        static_cast<unsigned>(y) < static_cast<unsigned>(bricks_[1] * kBrick) &&
        static_cast<unsigned>(z) < static_cast<unsigned>(bricks_[2] * kBrick)) {
        int o;
        const float* s = brickOf(x, y, z, o);
        constexpr int sy = kStored, sz = kStored * kStored;
        c[0] = s[o], c[1] = s[o + 1], c[2] = s[o + sy], c[3] = s[o + sy + 1];
        c[4] = s[o + sz], c[5] = s[o + sz + 1], c[6] = s[o + sz + sy], c[7] = s[o + sz + sy + 1];
    } else {
        for (int n = 0; n < 8; ++n) c[n] = voxel(i + (n & 1), j + ((n >> 1) & 1), k + ((n >> 2) & 1));
    }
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
