#include "render/DenseField.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace volt {

DenseField::DenseField(const openvdb::FloatGrid& grid, std::size_t maxBytes) : background_(grid.background()) {
    openvdb::CoordBBox box = grid.evalActiveVoxelBoundingBox();
    if (box.empty()) box = openvdb::CoordBBox(openvdb::Coord(0), openvdb::Coord(0));
    box.expand(1);
    lo_ = box.min();
    dims_ = box.dim();
    const double bytes = double(dims_[0]) * dims_[1] * dims_[2] * sizeof(float);
    if (bytes > double(maxBytes))
        throw std::length_error("a dense copy of " + std::to_string(dims_[0]) + "x" + std::to_string(dims_[1]) + "x" +
                                std::to_string(dims_[2]) + " voxels would need " +
                                std::to_string(static_cast<long long>(bytes / (1 << 20))) + " MiB");
    // Rows of x, split at leaf boundaries: each run of up to 8 voxels comes from one leaf or one
    // tile, so a row costs a probe per leaf width, not a tree lookup per voxel. Written once, by
    // several threads (the pages are touched where they are filled).
    values_.reset(new float[static_cast<std::size_t>(dims_[0]) * dims_[1] * dims_[2]]);
    using Leaf = openvdb::FloatTree::LeafNodeType;
    tbb::parallel_for(tbb::blocked_range<int>(0, dims_[2]), [&](const tbb::blocked_range<int>& r) {
        auto acc = grid.getConstAccessor();
        for (int z = r.begin(); z != r.end(); ++z)
            for (int y = 0; y < dims_[1]; ++y) {
                float* row = &values_[index(0, y, z)];
                for (int x = 0; x < dims_[0];) {
                    const openvdb::Coord ijk(lo_[0] + x, lo_[1] + y, lo_[2] + z);
                    constexpr int kDim = static_cast<int>(Leaf::DIM);
                    const int run = std::min(dims_[0] - x, kDim - (ijk[0] & (kDim - 1)));
                    if (const Leaf* leaf = acc.probeConstLeaf(ijk)) {
                        // A leaf's buffer has z fastest and x slowest: x steps by DIM^2.
                        const openvdb::Index offset = Leaf::coordToOffset(ijk);
                        for (int i = 0; i < run; ++i) row[x + i] = leaf->getValue(offset + i * kDim * kDim);
                    } else {
                        std::fill(row + x, row + x + run, acc.getValue(ijk));
                    }
                    x += run;
                }
            }
    });
    buildMacrocells();
}

void DenseField::buildMacrocells() {
    for (int a = 0; a < 3; ++a) macroDims_[a] = std::max(1, (dims_[a] - 1 + kMacroSize - 1) / kMacroSize);
    const std::size_t n = static_cast<std::size_t>(macroDims_[0]) * macroDims_[1] * macroDims_[2];
    macroMin_.resize(n);
    macroMax_.resize(n);
    tbb::parallel_for(tbb::blocked_range<int>(0, macroDims_[2]), [&](const tbb::blocked_range<int>& r) {
        for (int c = r.begin(); c != r.end(); ++c)
            for (int b = 0; b < macroDims_[1]; ++b)
                for (int a = 0; a < macroDims_[0]; ++a) {
                    float lo = std::numeric_limits<float>::infinity(), hi = -lo;
                    const int x1 = std::min(dims_[0] - 1, (a + 1) * kMacroSize);
                    const int y1 = std::min(dims_[1] - 1, (b + 1) * kMacroSize);
                    const int z1 = std::min(dims_[2] - 1, (c + 1) * kMacroSize);
                    for (int z = c * kMacroSize; z <= z1; ++z)
                        for (int y = b * kMacroSize; y <= y1; ++y)
                            for (int x = a * kMacroSize; x <= x1; ++x) {
                                const float v = values_[index(x, y, z)];
                                lo = std::min(lo, v);
                                hi = std::max(hi, v);
                            }
                    macroMin_[macroIndex(a, b, c)] = lo;
                    macroMax_[macroIndex(a, b, c)] = hi;
                }
    });
}

float DenseField::voxel(int i, int j, int k) const {
    const int x = i - lo_[0], y = j - lo_[1], z = k - lo_[2];
    if (x < 0 || y < 0 || z < 0 || x >= dims_[0] || y >= dims_[1] || z >= dims_[2]) return background_;
    return values_[index(x, y, z)];
}

openvdb::Vec3d DenseField::gradient(const openvdb::Vec3d& pIS) const {
    openvdb::Vec3d g;
    for (int a = 0; a < 3; ++a) {
        openvdb::Vec3d e(0.0);
        e[a] = 1.0;
        g[a] = 0.5 * (double(sample(pIS + e)) - double(sample(pIS - e)));
    }
    return g;
}

}  // namespace volt
