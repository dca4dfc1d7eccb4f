#pragma once
// The render-side copy of a float grid: a dense array over the active bounding box (plus one
// voxel of background around it) and a min/max macrocell grid for empty-space skipping.
// Built once per volume so that the inner loops never walk an OpenVDB tree.
//
// Coordinates are the grid's index space: voxel (i, j, k) has its value at (i, j, k) exactly,
// trilinear cells span [i, i+1] x [j, j+1] x [k, k+1].

#include <openvdb/openvdb.h>

#include <cmath>

#include <cstddef>
#include <memory>
#include <vector>

namespace volt {

class DenseField {
public:
    static constexpr int kMacroSize = 4;  ///< voxels per macrocell edge

    /// Throws std::length_error when the dense copy would take more than maxBytes.
    DenseField(const openvdb::FloatGrid& grid, std::size_t maxBytes);

    float background() const { return background_; }
    /// Box of the stored samples, in index space: [lo, hi] inclusive.
    const openvdb::Coord& lo() const { return lo_; }
    const openvdb::Coord& dims() const { return dims_; }

    /// The stored value at index coordinates (background outside).
    float voxel(int i, int j, int k) const;
    /// The 8 values at the corners of the trilinear cell with lowest corner (i, j, k), x fastest.
    void corners(int i, int j, int k, float c[8]) const;
    /// Trilinear interpolation at an index-space point.
    float sample(const openvdb::Vec3d& pIS) const;
    /// Central differences of the trilinear field (= trilinear interpolation of the voxels'
    /// central-difference gradients), so that normals are continuous across cells.
    openvdb::Vec3d gradient(const openvdb::Vec3d& pIS) const;

    /// Macrocell grid, in local coordinates: macrocell (a, b, c) covers the trilinear cells with
    /// local voxel origins in [a*kMacroSize, (a+1)*kMacroSize) and so on; min/max are over all
    /// their corners.
    const openvdb::Coord& macroDims() const { return macroDims_; }
    float macroMin(int a, int b, int c) const { return macroMin_[macroIndex(a, b, c)]; }
    float macroMax(int a, int b, int c) const { return macroMax_[macroIndex(a, b, c)]; }

private:
    std::size_t index(int x, int y, int z) const {
        return (static_cast<std::size_t>(z) * dims_[1] + y) * dims_[0] + x;
    }
    std::size_t macroIndex(int a, int b, int c) const {
        return (static_cast<std::size_t>(c) * macroDims_[1] + b) * macroDims_[0] + a;
    }
    void buildMacrocells();

    openvdb::Coord lo_, dims_, macroDims_;
    float background_ = 0.0f;
    std::unique_ptr<float[]> values_;  ///< every voxel of the box, written once by copyToDense
    std::vector<float> macroMin_, macroMax_;
};

// Inline: the isosurface search calls these in its innermost loops.
inline void DenseField::corners(int i, int j, int k, float c[8]) const {
    const int x = i - lo_[0], y = j - lo_[1], z = k - lo_[2];
    if (x >= 0 && y >= 0 && z >= 0 && x + 1 < dims_[0] && y + 1 < dims_[1] && z + 1 < dims_[2]) {
        const std::size_t i0 = index(x, y, z), sy = dims_[0], sz = static_cast<std::size_t>(dims_[0]) * dims_[1];
        c[0] = values_[i0], c[1] = values_[i0 + 1], c[2] = values_[i0 + sy], c[3] = values_[i0 + sy + 1];
        c[4] = values_[i0 + sz], c[5] = values_[i0 + sz + 1], c[6] = values_[i0 + sz + sy], c[7] = values_[i0 + sz + sy + 1];
    } else {
        for (int n = 0; n < 8; ++n) c[n] = voxel(i + (n & 1), j + ((n >> 1) & 1), k + ((n >> 2) & 1));
    }
}
inline float DenseField::sample(const openvdb::Vec3d& pIS) const {
    const double fx0 = std::floor(pIS[0]), fy0 = std::floor(pIS[1]), fz0 = std::floor(pIS[2]);
    const float fx = static_cast<float>(pIS[0] - fx0), fy = static_cast<float>(pIS[1] - fy0), fz = static_cast<float>(pIS[2] - fz0);
    float c[8];
    corners(static_cast<int>(fx0), static_cast<int>(fy0), static_cast<int>(fz0), c);
    const float x00 = c[0] + fx * (c[1] - c[0]), x10 = c[2] + fx * (c[3] - c[2]);
    const float x01 = c[4] + fx * (c[5] - c[4]), x11 = c[6] + fx * (c[7] - c[6]);
    const float y0 = x00 + fy * (x10 - x00), y1 = x01 + fy * (x11 - x01);
    return y0 + fz * (y1 - y0);
}

}  // namespace volt
