#include "volume/ScanArray.h"

#include "util/InputChecks.h"
#include "util/MemoryBudget.h"
#include "util/Progress.h"
#include "util/WholeFile.h"

#include <openvdb/tools/Dense.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>
#include <zlib.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>
#include <memory>
#include <stdexcept>

namespace volt {
namespace fs = std::filesystem;

namespace {

template <typename T>
double load(const unsigned char* p, bool swap) {
    return static_cast<double>(loadSwapped<T>(p, swap));
}

double decode(const unsigned char* p, ScalarType type, bool swap) {
    switch (type) {
    case ScalarType::UInt8: return p[0];
    case ScalarType::Int8: return static_cast<signed char>(p[0]);
    case ScalarType::UInt16: return load<std::uint16_t>(p, swap);
    case ScalarType::Int16: return load<std::int16_t>(p, swap);
    case ScalarType::UInt32: return load<std::uint32_t>(p, swap);
    case ScalarType::Int32: return load<std::int32_t>(p, swap);
    case ScalarType::UInt64: return load<std::uint64_t>(p, swap);
    case ScalarType::Int64: return load<std::int64_t>(p, swap);
    case ScalarType::Float32: return load<float>(p, swap);
    case ScalarType::Float64: return load<double>(p, swap);
    }
    return 0.0;
}

}  // namespace

void scanError(const fs::path& path, const std::string& what) {
    throw VolumeError(path.string() + ": " + what);
}

Affine spacingTransform(const std::array<double, 3>& spacing) {
    return Affine::scaling(openvdb::Vec3d(spacing.data()));
}

std::vector<unsigned char> readFileBytes(const fs::path& path, const std::function<double(std::string_view)>& most) {
    std::error_code ec;
    if (const std::string why = notAFile(path); !why.empty()) scanError(path, why);
    gzFile file = gzopen(path.c_str(), "rb");
    if (!file) scanError(path, "cannot open");
    gzbuffer(file, 1 << 20);
    std::vector<unsigned char> bytes;
    // Chunks from twice the file's size (a small file, a small buffer) doubling to 16 MiB; a
    // compressed file that inflates past the memory limit is refused as it grows.
    std::size_t chunk = std::clamp<std::size_t>(2 * std::size_t(fs::file_size(path, ec)), 1 << 16, 1 << 24);
    for (;; chunk = std::min<std::size_t>(2 * chunk, 1 << 24)) {
        const std::size_t at = bytes.size();
        if (const std::string why = tooMuchMemory(2.0 * double(at + chunk)); !why.empty()) {
            gzclose(file);
            scanError(path, "reading it " + why);
        }
        bytes.resize(at + chunk);
        const int n = gzread(file, bytes.data() + at, unsigned(chunk));
        if (n < 0) {
            int code = 0;
            const std::string why = gzerror(file, &code);
            gzclose(file);
            scanError(path, "cannot read (" + why + ")");
        }
        bytes.resize(at + static_cast<std::size_t>(n));
        if (most) {
            const double allowed = most(std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
            if (double(bytes.size()) > allowed) {
                gzclose(file);
                scanError(path, "holds more text than its headers declare values for (more than " +
                                    formatGiB(allowed) + ")");
            }
        }
        if (std::size_t(n) < chunk) break;
    }
    gzclose(file);
    return bytes;
}

Volume toVolume(const ScanArray& scan, const ValueOptions& options, const fs::path& source) {
    double count = 1.0;
    for (auto d : scan.dims) {
        if (d < 1) scanError(source, "has an empty dimension");
        count *= double(d);
    }
    if (double(scan.bytes.size()) < count * sizeOf(scan.type))
        scanError(source, "truncated: " + std::to_string(scan.dims[0]) + "x" + std::to_string(scan.dims[1]) +
                              "x" + std::to_string(scan.dims[2]) + " " + toString(scan.type) +
                              " samples need " + shortNumber(count * double(sizeOf(scan.type))) +
                              " bytes, the file has " + std::to_string(scan.bytes.size()));
    // The float copy and the grid built from it, which costs about as much again.
    if (const std::string why = tooMuchMemory(2.0 * count * sizeof(float)); !why.empty())
        scanError(source, "importing it " + why);
    if (scan.dims[0] > (1 << 30) || scan.dims[1] > (1 << 30) || scan.dims[2] > (1 << 30))
        scanError(source, "a dimension is larger than 2^30 voxels");

    const std::size_t n = static_cast<std::size_t>(count), stride = sizeOf(scan.type);
    const bool swap = scan.bigEndian != (std::endian::native == std::endian::big);
    std::unique_ptr<float[]> values(new float[n]);
    // The range, and the samples that are not finite numbers (as a float): those become the
    // background, with a notice, so that nothing downstream meets a NaN or an infinity.
    struct Range {
        double lo = std::numeric_limits<double>::infinity(), hi = -std::numeric_limits<double>::infinity();
        std::size_t nonFinite = 0;
    };
    const Range range = tbb::parallel_reduce(
        tbb::blocked_range<std::size_t>(0, n, 1 << 16), Range{},
        [&](const tbb::blocked_range<std::size_t>& r, Range acc) {
            for (std::size_t i = r.begin(); i != r.end(); ++i) {
                const double measured =
                    scan.slope * decode(&scan.bytes[i * stride], scan.type, swap) + scan.intercept;
                const double v = options.part == ValueOptions::Part::All        ? measured
                                 : options.part == ValueOptions::Part::Positive ? std::max(measured, 0.0)
                                                                                : std::max(-measured, 0.0);
                values[i] = static_cast<float>(v);
                if (std::isfinite(values[i])) {
                    acc.lo = std::min(acc.lo, v), acc.hi = std::max(acc.hi, v);
                } else {
                    values[i] = 0.0f;
                    ++acc.nonFinite;
                }
            }
            return acc;
        },
        [](Range a, Range b) {
            return Range{std::min(a.lo, b.lo), std::max(a.hi, b.hi), a.nonFinite + b.nonFinite};
        });
    if (range.nonFinite)
        notice(source.string() + ": " + std::to_string(range.nonFinite) +
               " samples are not finite numbers (NaN or infinity); they are left empty");
    const bool anyFinite = range.lo <= range.hi;
    if (options.normalize && anyFinite) {
        const double scale = range.hi > range.lo ? 1.0 / (range.hi - range.lo) : 0.0;
        for (std::size_t i = 0; i < n; ++i) values[i] = static_cast<float>((values[i] - range.lo) * scale);
    }

    const Affine& w = scan.worldFromIndex;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 4; ++c)
            if (!std::isfinite(c < 3 ? w.linear(r, c) : w.offset[r]))
                scanError(source, "its voxel spacing, orientation or origin is not finite");
    const openvdb::Mat4d m = w.toMat4();
    if (!(std::abs(m.getMat3().det()) >= 1e-12))
        scanError(source, "has a degenerate voxel spacing or orientation");

    Volume v;
    v.kind = VolumeKind::Scalar;
    v.density = openvdb::FloatGrid::create(0.0f);
    v.density->setName("density");
    const openvdb::CoordBBox box(
        openvdb::Coord(0),
        openvdb::Coord(int(scan.dims[0] - 1), int(scan.dims[1] - 1), int(scan.dims[2] - 1)));
    const openvdb::tools::Dense<float, openvdb::tools::LayoutXYZ> dense(box, values.get());
    openvdb::tools::copyFromDense(dense, *v.density, /*tolerance=*/0.0f);
    try {
        v.setTransform(openvdb::math::Transform::createLinearTransform(m));
    } catch (
        const openvdb::ArithmeticError&) {  // a scale OpenVDB takes for zero, though the determinant is not
        scanError(source, "has a degenerate voxel spacing or orientation");
    }
    if (options.normalize)
        v.valueRange = openvdb::Vec2d(0.0, 1.0);
    else if (anyFinite)
        v.valueRange = openvdb::Vec2d(range.lo, range.hi);
    v.extra = scan.extra;
    if (options.part != ValueOptions::Part::All)
        v.extra["part"] = options.part == ValueOptions::Part::Positive ? "positive" : "negative (negated)";
    v.extra.emplace("source_type", toString(scan.type));  // unless the reader named it (rescaled to float)
    v.validate();
    return v;
}

}  // namespace volt
