#pragma once
// The render-side copy of a float grid: a dense array over the active bounding box (plus one
// voxel of background around it) and a min/max macrocell grid for empty-space skipping.
// Built once per volume so that the inner loops never walk an OpenVDB tree.
//
// Coordinates are the grid's index space: voxel (i, j, k) has its value at (i, j, k) exactly,
// trilinear cells span [i, i+1] x [j, j+1] x [k, k+1].

#include <openvdb/openvdb.h>

#include <cstddef>
#include <memory>
#include <vector>

namespace volt {

class DenseField {
public:
    static constexpr int kMacroSize = 8;  ///< voxels per macrocell edge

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
    /// local voxel origins in [a*8, a*8+8) and so on; min/max are over all their corners.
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

}  // namespace volt
