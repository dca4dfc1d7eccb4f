#include "volume/ScanArray.h"

#include "util/InputChecks.h"
#include "util/MemoryBudget.h"
#include "util/Progress.h"
#include "util/WholeFile.h"

#include <openvdb/tools/Prune.h>
#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>
#include <zlib.h>

#include <algorithm>
#include <atomic>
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
void decodeAs(const unsigned char* p, std::size_t n, bool swap, double slope, double intercept, float* out) {
    for (std::size_t i = 0; i < n; ++i) out[i] = float(slope * double(loadSwapped<T>(p + i * sizeof(T), swap)) + intercept);
}

// n samples of `type` from p as floats, slope * stored + intercept.
void decodeRow(const unsigned char* p, std::size_t n, ScalarType type, bool swap, double slope, double intercept,
               float* out) {
    switch (type) {
    case ScalarType::UInt8: return decodeAs<std::uint8_t>(p, n, swap, slope, intercept, out);
    case ScalarType::Int8: return decodeAs<std::int8_t>(p, n, swap, slope, intercept, out);
    case ScalarType::UInt16: return decodeAs<std::uint16_t>(p, n, swap, slope, intercept, out);
    case ScalarType::Int16: return decodeAs<std::int16_t>(p, n, swap, slope, intercept, out);
    case ScalarType::UInt32: return decodeAs<std::uint32_t>(p, n, swap, slope, intercept, out);
    case ScalarType::Int32: return decodeAs<std::int32_t>(p, n, swap, slope, intercept, out);
    case ScalarType::UInt64: return decodeAs<std::uint64_t>(p, n, swap, slope, intercept, out);
    case ScalarType::Int64: return decodeAs<std::int64_t>(p, n, swap, slope, intercept, out);
    case ScalarType::Float32: return decodeAs<float>(p, n, swap, slope, intercept, out);
    case ScalarType::Float64: return decodeAs<double>(p, n, swap, slope, intercept, out);
    }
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

namespace {

using Leaf = openvdb::FloatTree::LeafNodeType;
constexpr int kLeaf = int(Leaf::DIM);

// The value range of what was built, and the samples that were not finite numbers.
struct Range {
    double lo = std::numeric_limits<double>::infinity(), hi = -std::numeric_limits<double>::infinity();
    std::size_t nonFinite = 0;
    void add(const Range& o) { lo = std::min(lo, o.lo), hi = std::max(hi, o.hi), nonFinite += o.nonFinite; }
};

// One leaf's place in the grid: a leaf, an active tile of one value, or (neither) nothing.
struct Piece {
    openvdb::Coord origin;
    std::unique_ptr<Leaf> leaf;
    float tile = 0.0f;
    bool activeTile = false;
};

// The scan's samples, 8 slices (one slab of leaves) at a time, each slab in the task that asks:
// a view into `bytes`, or filled by the reader's `slabs`.
class Slabs {
public:
    Slabs(const ScanArray& scan) : scan_(scan), slice_(std::size_t(scan.dims[0] * scan.dims[1]) * sizeOf(scan.type)) {}
    std::int64_t count() const { return (scan_.dims[2] + kLeaf - 1) / kLeaf; }
    const unsigned char* slab(std::int64_t s, std::vector<unsigned char>& buffer) const {
        const std::int64_t z0 = s * kLeaf, n = std::min<std::int64_t>(kLeaf, scan_.dims[2] - z0);
        if (!scan_.slabs) return scan_.bytes.data() + std::size_t(z0) * slice_;
        buffer.resize(std::size_t(n) * slice_);
        scan_.slabs(z0, n, buffer.data());
        return buffer.data();
    }

private:
    const ScanArray& scan_;
    std::size_t slice_;
};

// body(s) for s in [0, count), in parallel but taken in ascending order: a reader's slabs come
// from files being read ahead in that order, so no thread waits at the far end of the scan.
template <typename Body>
void inOrder(std::int64_t count, Body body) {
    std::atomic<std::int64_t> next{0};
    const int workers = tbb::this_task_arena::max_concurrency();
    tbb::parallel_for(0, workers, [&](int) {
        for (std::int64_t s; (s = next.fetch_add(1)) < count;) body(s);
    });
}

}  // namespace

Volume toVolume(const ScanArray& scan, const ValueOptions& options, const fs::path& source) {
    double count = 1.0;
    for (auto d : scan.dims) {
        if (d < 1) scanError(source, "has an empty dimension");
        count *= double(d);
    }
    if (!scan.slabs && double(scan.bytes.size()) < count * sizeOf(scan.type))
        scanError(source, "truncated: " + std::to_string(scan.dims[0]) + "x" + std::to_string(scan.dims[1]) +
                              "x" + std::to_string(scan.dims[2]) + " " + toString(scan.type) +
                              " samples need " + shortNumber(count * double(sizeOf(scan.type))) +
                              " bytes, the file has " + std::to_string(scan.bytes.size()));
    // The grid: a float a voxel at most, and its nodes.
    if (const std::string why = tooMuchMemory(1.1 * count * sizeof(float)); !why.empty())
        scanError(source, "importing it " + why);
    if (scan.dims[0] > (1 << 30) || scan.dims[1] > (1 << 30) || scan.dims[2] > (1 << 30))
        scanError(source, "a dimension is larger than 2^30 voxels");

    const std::int64_t nx = scan.dims[0], ny = scan.dims[1], nz = scan.dims[2];
    const std::size_t stride = sizeOf(scan.type);
    const bool swap = scan.bigEndian != (std::endian::native == std::endian::big);
    // A row of samples as the measured values (the part asked for), into out.
    auto measured = [&](const unsigned char* p, std::size_t n, float* out) {
        decodeRow(p, n, scan.type, swap, scan.slope, scan.intercept, out);
        if (options.part == ValueOptions::Part::Positive)
            for (std::size_t i = 0; i < n; ++i) out[i] = std::max(out[i], 0.0f);
        else if (options.part == ValueOptions::Part::Negative)
            for (std::size_t i = 0; i < n; ++i) out[i] = std::max(-out[i], 0.0f);
    };
    const Slabs slabs(scan);
    const bool integers = scan.type != ScalarType::Float32 && scan.type != ScalarType::Float64;
    // Normalizing needs the range first: one pass more over the samples (for a reader's slabs,
    // decoding them twice).
    Range range;
    if (options.normalize) {
        tbb::enumerable_thread_specific<Range> ranges;
        inOrder(slabs.count(), [&](std::int64_t s) {
            std::vector<unsigned char> buffer;
            const unsigned char* p = slabs.slab(s, buffer);
            const std::int64_t rows = ny * std::min<std::int64_t>(kLeaf, nz - s * kLeaf);
            Range& r = ranges.local();
            std::vector<float> row(static_cast<std::size_t>(nx));
            for (std::int64_t y = 0; y < rows; ++y) {
                measured(p + std::size_t(y * nx) * stride, row.size(), row.data());
                for (const float v : row)
                    if (std::isfinite(v)) r.lo = std::min(r.lo, double(v)), r.hi = std::max(r.hi, double(v));
            }
        });
        for (const Range& r : ranges) range.add(r);
    }
    const double normalizedLo = range.lo, scale = range.hi > range.lo ? 1.0 / (range.hi - range.lo) : 0.0;

    // Each slab's leaves, in parallel: a sample that is not a finite number (as a float) becomes
    // the background, with a notice, so that nothing downstream meets a NaN or an infinity; a
    // leaf of one active value becomes a tile, one of nothing but the background is left out.
    const std::int64_t lx = (nx + kLeaf - 1) / kLeaf, ly = (ny + kLeaf - 1) / kLeaf;
    std::vector<std::vector<Piece>> pieces(std::size_t(slabs.count()));
    tbb::enumerable_thread_specific<Range> ranges;
    // Each thread's buffers, reused slab after slab: fresh ones would be fresh pages each time.
    tbb::enumerable_thread_specific<std::pair<std::vector<unsigned char>, std::vector<float>>> buffers;
    inOrder(slabs.count(), [&](std::int64_t s) {
        auto& [buffer, values] = buffers.local();
        const unsigned char* p = slabs.slab(s, buffer);
        const std::int64_t z0 = s * kLeaf, z1 = std::min(nz, z0 + kLeaf);
        Range& r = ranges.local();
        std::vector<Piece>& out = pieces[std::size_t(s)];
        // The slab's measured values, a row at a time of each of its slices; then those that are
        // not finite numbers made the background, the range taken, and normalized if asked.
        const std::int64_t depth = z1 - z0;
        values.resize(std::size_t(nx * ny * depth));
        for (std::int64_t y = 0; y < ny * depth; ++y)
            measured(p + std::size_t(y * nx) * stride, std::size_t(nx), values.data() + y * nx);
        {
            float lo = float(r.lo), hi = float(r.hi);
            std::size_t nonFinite = 0;
            if (integers) {  // finite, and what their rescale makes of them: a loop in vector lanes
                for (const float v : values) lo = v < lo ? v : lo, hi = v > hi ? v : hi;
            } else {
                for (float& v : values) {
                    if (!std::isfinite(v)) [[unlikely]] {
                        v = 0.0f, ++nonFinite;
                        continue;
                    }
                    lo = std::min(lo, v), hi = std::max(hi, v);
                }
            }
            r.lo = std::min(r.lo, double(lo)), r.hi = std::max(r.hi, double(hi)), r.nonFinite += nonFinite;
            if (options.normalize)
                for (float& v : values) v = float((v - normalizedLo) * scale);
        }
        // Read in the slab's order, written in the leaf's (z fastest: 2 KiB that stay in cache);
        // the mask's word x gets bit (y << 3 | z).
        for (std::int64_t by = 0; by < ly; ++by)
            for (std::int64_t bx = 0; bx < lx; ++bx) {
                const openvdb::Coord origin(int(bx * kLeaf), int(by * kLeaf), int(z0));
                auto leaf = std::make_unique<Leaf>(origin, 0.0f, false);
                float* data = leaf->buffer().data();
                auto& mask = leaf->getValueMask();
                const std::int64_t x0 = origin[0], y0 = origin[1], x1 = std::min(nx, x0 + std::int64_t(kLeaf)),
                                   y1 = std::min(ny, y0 + std::int64_t(kLeaf));
                const float first = values[std::size_t(y0 * nx + x0)];
                bool uniform = x1 - x0 == kLeaf && y1 - y0 == kLeaf && depth == kLeaf;
                std::uint64_t words[kLeaf] = {};
                for (std::int64_t z = 0; z < depth; ++z)
                    for (std::int64_t y = y0; y < y1; ++y) {
                        const float* row = values.data() + (z * ny + y) * nx;
                        const int bit = int(((y - y0) << 3) | z);
                        for (std::int64_t x = x0; x < x1; ++x) {
                            const float v = row[x];
                            data[((x - x0) << 6) | bit] = v;
                            words[x - x0] |= std::uint64_t(v != 0.0f) << bit;
                            uniform &= v == first;
                        }
                    }
                std::uint64_t all = ~std::uint64_t(0), any = 0;
                for (int w = 0; w < kLeaf; ++w) {
                    mask.template getWord<std::uint64_t>(openvdb::Index(w)) = words[w];
                    all &= words[w], any |= words[w];
                }
                Piece piece{origin, nullptr};
                if (!any) continue;  // background only (a leaf at the scan's edge included)
                if (uniform && all == ~std::uint64_t(0)) {
                    piece.tile = first, piece.activeTile = true;
                } else {
                    piece.leaf = std::move(leaf);
                }
                out.push_back(std::move(piece));
            }
    });
    range = Range{};
    for (const Range& r : ranges) range.add(r);
    if (range.nonFinite)
        notice(source.string() + ": " + std::to_string(range.nonFinite) +
               " samples are not finite numbers (NaN or infinity); they are left empty");
    const bool anyFinite = range.lo <= range.hi;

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
    {
        openvdb::FloatGrid::Accessor acc = v.density->getAccessor();
        for (std::vector<Piece>& slab : pieces)
            for (Piece& piece : slab) {
                if (piece.leaf)
                    acc.addLeaf(piece.leaf.release());
                else
                    acc.addTile(1, piece.origin, piece.tile, true);
            }
    }
    openvdb::tools::pruneTiles(v.density->tree(), 0.0f);  // as copyFromDense: equal tiles merged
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
