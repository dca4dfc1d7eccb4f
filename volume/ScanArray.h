#pragma once
// A scanned volume as its file stores it: a dense array of one scalar type, x fastest, and where
// its samples lie in the world. Every scan reader (NIfTI, INR, SLC, TIFF, raw) produces one;
// toVolume() turns it into the native, sparse volume.
//
//   volt::ScanArray scan;
//   scan.dims = {256, 256, 128};
//   scan.type = volt::ScalarType::UInt16;
//   scan.bytes = ...;                          // dims product * 2 bytes
//   scan.worldFromIndex = volt::scaling({0.5, 0.5, 2.0});
//   volt::Volume v = volt::toVolume(scan, {}, "scan.raw");

#include "util/ScalarType.h"
#include "volume/Affine.h"
#include "volume/Volume.h"

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <functional>
#include <string_view>
#include <map>
#include <string>
#include <vector>

namespace volt {

/// The index-to-world map of voxels `spacing` apart, the first at the origin.
Affine spacingTransform(const std::array<double, 3>& spacing);

struct ScanArray {
    std::array<std::int64_t, 3> dims{0, 0, 0};
    ScalarType type = ScalarType::UInt8;
    bool bigEndian = false;                    ///< byte order of the stored samples
    std::vector<unsigned char> bytes;          ///< dims product * sizeOf(type), x fastest, then y, then z
    /// Instead of `bytes`: fills `count` whole slices from slice z0 into out (native byte order),
    /// called from several threads at once, for slabs in ascending order, each slab once (twice
    /// when normalizing, whose range comes first); a reader that decodes slice by slice (DICOM)
    /// so never holds the whole array. Throws VolumeError.
    std::function<void(std::int64_t z0, std::int64_t count, unsigned char* out)> slabs;
    Affine worldFromIndex;                     ///< index (i, j, k) to world
    double slope = 1.0, intercept = 0.0;       ///< value = slope * stored + intercept
    std::map<std::string, std::string> extra;  ///< metadata the file gives (units, atoms), kept in the volume
};

struct ValueOptions {
    bool normalize = false;  ///< map the data's [min, max] to [0, 1]
    /// A signed field's part: the positive values as they are, or the negative ones negated (an
    /// orbital's two lobes as two volumes); the rest becomes 0, not stored.
    enum class Part { All, Positive, Negative } part = Part::All;
};

/// The native volume of a scan: kind scalar, density = the measured value (or normalized),
/// inactive where it is 0, the transform and spacing of the scan, value_range the data's range
/// and metadata volt:source_type. Built 8 slices (a slab of leaves) at a time, in parallel, from
/// the array or from `slabs`: no dense copy of the volume is made. Throws VolumeError "source:
/// reason" when the array and its size disagree or its spacing is degenerate.
Volume toVolume(const ScanArray& scan, const ValueOptions& options, const std::filesystem::path& source);

/// Throws VolumeError "path: what": how every scan reader reports a broken file.
[[noreturn]] void scanError(const std::filesystem::path& path, const std::string& what);

/// A T stored at p, its bytes reversed when `swap` (the file's byte order is not the machine's).
template <typename T>
T loadSwapped(const unsigned char* p, bool swap) {
    unsigned char b[sizeof(T)];
    std::memcpy(b, p, sizeof(T));
    if (swap) std::reverse(b, b + sizeof(T));
    T v;
    std::memcpy(&v, b, sizeof(T));
    return v;
}

/// Reads a whole file, gzip-compressed or not. Throws VolumeError "path: reason". `most`, when
/// given, is asked after each chunk for the most bytes the text read so far can need, from the
/// counts its headers declare: a file that inflates (or runs on) past that is refused then, not
/// once it has filled the memory (4 MB of .cube.gz that declare 8 values inflated to 2.2 GB).
std::vector<unsigned char> readFileBytes(const std::filesystem::path& path,
                                         const std::function<double(std::string_view)>& most = {});

/// For a text format's `most`: bytes a header and its values may take, `values` numbers of at
/// most 64 characters each (with their spaces) after 64 MiB of header, comments and atoms.
inline double textBytesFor(double values) { return 64.0 * 1048576.0 + 64.0 * values; }

}  // namespace volt
