#pragma once
// Volumes through the API: .vdb files read and written, a volume's grids as dense arrays and
// back, and what `volt info` prints. Every function throws volt::Error (api/Error.h).
//
//   volt::Volume v = volt::api::readVolume("samples/nut.vdb");
//   volt::api::DenseArray d = volt::api::toDense(v);            // d.values[x + nx * (y + ny * z)]
//   for (float& x : d.values) x = 1.0f - x;
//   volt::api::writeVolume(volt::api::fromDense(d), "inverse.vdb");
//   std::cout << volt::api::describeVolume("samples/nut.vdb");

#include "volume/Volume.h"
#include "volume/VolumeInfo.h"

#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace volt::api {

Volume readVolume(const std::filesystem::path& path);
/// Atomic (a temporary renamed into place); a destination Volt may not replace is refused.
void writeVolume(const Volume& volume, const std::filesystem::path& path);
/// Before long work: throws unless `path` can be written as an output (util/AtomicFile.h).
void checkOutput(const std::filesystem::path& path);
/// The report `volt info FILE` prints: grids, sizes, transform, metadata, the density's surface
/// extent and percentiles (volume/VolumeInfo.h), a histogram with options.histogramBins.
std::string describeVolume(const std::filesystem::path& path, const InfoOptions& options = {});

/// A grid as a dense box of samples, x fastest: `channels` floats a voxel (1 for the density, 3
/// for the color), values outside the grid's active voxels its background.
struct DenseArray {
    std::array<std::int64_t, 3> size{0, 0, 0};  ///< voxels along x, y, z
    std::array<std::int64_t, 3> origin{0, 0, 0};  ///< the index of the first sample
    int channels = 1;
    std::vector<float> values;
    /// World from index space, row-major 4x4 (column vectors: world = M * [i, j, k, 1]).
    std::array<double, 16> worldFromIndex{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
};

/// The volume's "density" or "color" grid over its active bounding box (or `box`, min and max
/// index inclusive). Refuses a box larger than the memory this process may use.
DenseArray toDense(const Volume& volume, const std::string& grid = "density",
                   std::optional<std::array<std::int64_t, 6>> box = std::nullopt);
/// A volume from a dense density (and a color of the same size, origin and transform): zero
/// densities are not stored. `kind` says what the values are (VolumeKind, Scalar for data).
Volume fromDense(const DenseArray& density, const DenseArray* color = nullptr, VolumeKind kind = VolumeKind::Scalar);

}  // namespace volt::api
