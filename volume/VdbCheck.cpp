#include "volume/VdbCheck.h"

#include "util/InputChecks.h"
#include "volume/Volume.h"

#include <unistd.h>

#include <cerrno>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstring>
#include <set>
#include <vector>

namespace volt {
namespace fs = std::filesystem;

namespace {

constexpr std::uint32_t kOldest = openvdb::OPENVDB_FILE_VERSION_NODE_MASK_COMPRESSION;  // 222
constexpr std::uint32_t kCompressZip = 0x1, kCompressActiveMask = 0x2, kCompressBlosc = 0x4;

// Value sizes of the tree types Volt lets OpenVDB read: full, and as half floats.
struct ValueKind {
    const char* name;
    std::size_t bytes, halfBytes;
};
constexpr ValueKind kValues[] = {{"float", 4, 2},  {"double", 8, 2}, {"int32", 4, 4},  {"int64", 8, 8},
                                 {"vec3s", 12, 6}, {"vec3d", 24, 6}, {"vec3i", 12, 12}};

using Mask = std::vector<std::uint64_t>;

std::size_t countOn(const Mask& m) {
    std::size_t n = 0;
    for (std::uint64_t w : m) n += std::size_t(std::popcount(w));
    return n;
}

// The bits set in a mask, lowest first.
template <typename F>
void forEachOn(const Mask& m, F f) {
    for (std::size_t w = 0; w < m.size(); ++w)
        for (std::uint64_t bits = m[w]; bits; bits &= bits - 1)
            f(w * 64 + std::size_t(std::countr_zero(bits)));
}

// One child of the root: its key, its upper node's child mask, its lower nodes' origins and child masks.
struct Branch {
    std::array<std::int32_t, 3> origin;
    Mask upperChildren;
    std::vector<openvdb::Coord> lowerOrigins;
    std::vector<Mask> lowerChildren;
};

class Walker {
public:
    Walker(const unsigned char* data, std::size_t size, const fs::path& path)
        : p_(data), size_(size), path_(path) {}
    Walker(int fd, std::size_t size, const fs::path& path, const TopologyChecked& topologyChecked)
        : size_(size), path_(path), fd_(fd), topologyChecked_(topologyChecked) {}

    VdbLayout file() {
        skip(8, "the header");  // the magic number, checked by the caller
        version_ = get<std::uint32_t>("the header");
        layout_.fileVersion = version_;
        if (version_ > openvdb::OPENVDB_FILE_VERSION)
            throw VolumeError(path_.string() + ": written in VDB file version " + std::to_string(version_) +
                              ", newer than this OpenVDB reads (" +
                              std::to_string(openvdb::OPENVDB_FILE_VERSION) + ")");
        if (version_ < kOldest)
            throw VolumeError(path_.string() + ": VDB file version " + std::to_string(version_) +
                              " predates OpenVDB 3; save it again with a newer OpenVDB");
        layout_.libraryVersion.first = get<std::uint32_t>("the header");
        layout_.libraryVersion.second = get<std::uint32_t>("the header");
        get<std::uint8_t>("the header");  // whether grid offsets are stored
        need(36, "the header");
        const unsigned char* uuid = here(36);
        for (int i = 0; i < 36; ++i) {
            const char c = char(uuid[i]);
            const bool dash = i == 8 || i == 13 || i == 18 || i == 23;
            if (dash ? c != '-' : !std::isxdigit(static_cast<unsigned char>(c)))
                fail("the file's UUID is malformed");
        }
        at_ += 36;
        metadata();
        const std::int32_t grids = get<std::int32_t>("the grid count");
        if (grids < 0) fail("the grid count is negative");
        need(36.0 * grids, "the grid descriptors");
        for (std::int32_t g = 0; g < grids; ++g) grid();
        if (const std::string why = tooMuchMemory(treeBytes(true)); !why.empty())
            throw VolumeError(path_.string() + ": reading its grids " + why);
        return std::move(layout_);
    }

private:
    [[noreturn]] void fail(const std::string& what) const {
        throw VolumeError(path_.string() + ": corrupt VDB file (" + what + ", at byte " +
                          std::to_string(at_) + ")");
    }
    std::size_t remaining() const { return size_ - at_; }
    // What the trees walked so far take once read: their nodes, and with `values` their leaves' values.
    double treeBytes(bool values) const {
        const double entry = std::max<double>(8, double(valueBytes_));
        return double(upper_) * (32768.0 * entry + 8192) + double(lower_) * (4096.0 * entry + 1024) +
               double(leaves_) * ((values ? 512.0 * double(valueBytes_) : 0.0) + 128);
    }
    // The n bytes at the cursor, which need() has found present: in memory, or read from the file
    // into a window of 64 KiB or more. Walking a mapping set a page table entry for each page,
    // which on the 2-core virtual machine cost three times the copy: 2048^3's 190 MB took 129 ms
    // mapped, 44 ms read (larger windows were no quicker, and cost 256^3 more in fresh memory).
    const unsigned char* here(std::size_t n) {
        if (fd_ < 0) return p_ + at_;
        if (at_ < windowAt_ || at_ + n > windowAt_ + window_.size()) {
            constexpr std::size_t kWindow = std::size_t(64) << 10;
            window_.resize(std::min(std::max(kWindow, n), remaining()));
            windowAt_ = at_;
            for (std::size_t got = 0; got < window_.size();) {
                const ssize_t r = ::pread(fd_, window_.data() + got, window_.size() - got, off_t(at_ + got));
                if (r < 0 && errno == EINTR) continue;
                if (r <= 0)
                    throw VolumeError(path_.string() +
                                      ": cannot be read (it changed or failed while it was being checked)");
                got += std::size_t(r);
            }
        }
        return window_.data() + (at_ - windowAt_);
    }
    void need(double n, const char* what) const {
        // A length or count beyond the bytes present: the file was cut short, or the number is garbage.
        if (!(n <= double(remaining())))
            throw VolumeError(path_.string() + ": truncated VDB file (it ends inside " + what + ")");
    }
    void skip(double n, const char* what) {
        need(n, what);
        at_ += std::size_t(n);
    }
    template <typename T>
    T get(const char* what) {
        need(sizeof(T), what);
        T v;
        std::memcpy(&v, here(sizeof(T)), sizeof(T));
        at_ += sizeof(T);
        return v;
    }
    std::string string(const char* what) {
        const std::uint32_t n = get<std::uint32_t>(what);
        need(n, what);
        std::string s(reinterpret_cast<const char*>(here(n)), n);
        at_ += n;
        return s;
    }
    Mask mask(std::size_t bits, const char* what) {
        Mask m(bits / 64);
        need(double(bits / 8), what);
        std::memcpy(m.data(), here(bits / 8), bits / 8);
        at_ += bits / 8;
        return m;
    }

    // A metadata map: count, then name, type name, byte count and value of each entry.
    void metadata() {
        const std::uint32_t count = get<std::uint32_t>("a metadata count");
        need(12.0 * count, "the metadata");
        for (std::uint32_t i = 0; i < count; ++i) {
            string("a metadata name");
            const std::string type = string("a metadata type");
            const std::uint32_t bytes = get<std::uint32_t>("a metadata entry");
            need(bytes, "a metadata value");
            const std::size_t end = at_ + bytes;
            if (type == "__delayedload") {
                delayedLoad(bytes);
            } else if (type != "string" && openvdb::Metadata::isRegisteredType(type)) {
                skip(openvdb::Metadata::createMetadata(type)->size(),
                     "a metadata value");  // read at its type's size
                continue;
            }
            at_ = end;  // strings and unknown types: the byte count
        }
    }

    // OpenVDB's per-leaf table for delayed loading: a count, then a block of one-byte masks and
    // one of eight-byte sizes (absent when its length reads 0xffffffff), each stored plain
    // (length 0) or as a blosc block whose uncompressed size must be what the count says.
    void delayedLoad(std::uint32_t bytes) {
        if (bytes == 0) return;
        const std::size_t start = at_;
        const std::uint32_t count = get<std::uint32_t>("the delayed-load table");
        if (count > size_ / 64) fail("the delayed-load table counts more leaves than the file can hold");
        for (const std::size_t item : {1, 8}) {
            const std::uint32_t stored = get<std::uint32_t>("the delayed-load table");
            if (item == 8 && stored == 0xffffffffu) break;
            if (stored == 0) {
                skip(double(count) * double(item), "the delayed-load table");
                continue;
            }
            bloscHeader(stored, std::size_t(count) * item, /*padded=*/true);
            skip(stored, "the delayed-load table");
        }
        if (at_ - start > bytes) fail("the delayed-load table overflows its metadata entry");
    }

    // A blosc block of `stored` bytes at the cursor must say it holds `bytes` (or, `padded`,
    // the 128 bytes OpenVDB pads shorter buffers to before compressing them).
    void bloscHeader(std::uint64_t stored, std::size_t bytes, bool padded) {
        need(double(stored), "a compressed block");
        if (stored < 16) fail("a blosc block is shorter than its header");
        std::uint32_t nbytes, cbytes;
        const unsigned char* header = here(16);
        std::memcpy(&nbytes, header + 4, 4);
        std::memcpy(&cbytes, header + 12, 4);
        if ((nbytes != bytes && !(padded && bytes < 128 && nbytes == 128)) || cbytes > stored)
            fail("a blosc block's sizes do not match what it holds");
    }

    void grid() {
        VdbLayout::Grid& out = layout_.grids.emplace_back();
        out.name = string("a grid name");
        std::string type = string("a grid type");
        half_ = type.size() > 10 && type.ends_with("_HalfFloat");
        if (half_) type.resize(type.size() - 10);
        const bool instance = !string("a grid's instance parent").empty();
        skip(24, "a grid descriptor");  // grid, block and end offsets
        if (!openvdb::GridBase::isRegistered(type))
            throw VolumeError(path_.string() + ": holds a grid of unknown type " + printable(type));
        const ValueKind* kind = nullptr;
        for (const ValueKind& k : kValues)
            if (type == std::string("Tree_") + k.name + "_5_4_3") kind = &k;
        if (!kind)
            throw VolumeError(path_.string() + ": holds a grid of type " + printable(type) +
                              ", which Volt does not read");
        valueBytes_ = std::max(valueBytes_, kind->bytes);
        out.start = at_;
        compression_ = get<std::uint32_t>("a grid's compression flags");
        out.half = half_, out.compression = compression_;
        out.floats = kind == &kValues[0], out.colors = kind == &kValues[4], out.instance = instance;
        metadata();
        transform();
        if (instance) return;  // shares another grid's tree
        get<std::int32_t>("a tree's buffer count");
        tree(*kind, out);
    }

    void transform() {
        const std::string map = string("a grid's transform");
        int doubles = 0;
        if (map == "AffineMap" || map == "UnitaryMap")
            doubles = 16;
        else if (map == "ScaleMap" || map == "UniformScaleMap")
            doubles = 15;
        else if (map == "ScaleTranslateMap" || map == "UniformScaleTranslateMap")
            doubles = 18;
        else if (map == "TranslationMap")
            doubles = 3;
        else
            throw VolumeError(path_.string() + ": a grid's transform " + printable(map) +
                              " is not a linear map Volt reads");
        need(8.0 * doubles, "a grid's transform");
        std::array<double, 18> v{};
        std::memcpy(v.data(), here(8 * std::size_t(doubles)), 8 * std::size_t(doubles));
        at_ += 8 * std::size_t(doubles);
        for (int i = 0; i < doubles; ++i)
            if (!std::isfinite(v[i])) fail("a grid's transform is not finite");
        const bool scales = map.find("Scale") != std::string::npos;
        const std::size_t scale =
            map.find("Translate") != std::string::npos ? 3 : 0;  // after the translation
        if (scales && (v[scale] == 0.0 || v[scale + 1] == 0.0 || v[scale + 2] == 0.0))
            fail("a grid's transform has a zero scale");
        if (doubles == 16) {
            openvdb::Mat4d m;
            std::memcpy(m.asPointer(), v.data(), 128);
            if (!(std::abs(m.getMat3().det()) > 1e-300)) fail("a grid's transform is singular");
        }
    }

    void tree(const ValueKind& kind, VdbLayout::Grid& out) {
        skip(double(kind.bytes), "a tree's background");
        const std::uint32_t tiles = get<std::uint32_t>("a root node"),
                            children = get<std::uint32_t>("a root node");
        const std::size_t tileBytes = 12 + kind.bytes + 1;
        need(double(tiles) * double(tileBytes), "a root node's tiles");
        std::set<std::array<std::int32_t, 3>> keys;
        auto key = [&](const char* what) {
            std::array<std::int32_t, 3> c;
            for (auto& x : c) x = get<std::int32_t>(what);
            for (auto x : c)
                if (x % 4096 != 0) fail(std::string(what) + " is not at a multiple of 4096 voxels");
            if (!keys.insert(c).second) fail(std::string(what) + " repeats an origin");
            return c;
        };
        for (std::uint32_t t = 0; t < tiles; ++t) {
            key("a root tile");
            skip(double(kind.bytes), "a root tile");
            if (get<std::uint8_t>("a root tile") > 1) fail("a root tile's active flag is not 0 or 1");
        }
        // The least a child takes: its origin and its two 4096-byte masks.
        need(double(children) * (12 + 8192), "a root node's children");
        std::vector<Branch> branches;
        for (std::uint32_t c = 0; c < children; ++c) {
            Branch b;
            b.origin = key("a root child");
            b.upperChildren = internal(32768, kind);
            ++upper_;
            forEachOn(b.upperChildren,
                      [&](std::size_t i) {  // x slowest, as OpenVDB numbers a node's children
                          b.lowerOrigins.push_back(openvdb::Coord(b.origin[0] + int(i >> 10) * 128,
                                                                  b.origin[1] + int((i >> 5) & 31) * 128,
                                                                  b.origin[2] + int(i & 31) * 128));
                          b.lowerChildren.push_back(internal(4096, kind));
                          ++lower_;
                          for (std::size_t l = 0, m = countOn(b.lowerChildren.back()); l < m; ++l) {
                              mask(512, "a leaf's mask");
                              ++leaves_;
                          }
                      });
            branches.push_back(std::move(b));
        }
        // What OpenVDB's readTopology reads is checked: a reader may start on it, if the nodes fit.
        if (topologyChecked_ && out.floats && tooMuchMemory(treeBytes(false)).empty())
            topologyChecked_(layout_, out);
        // The leaves' values follow, in the order of the root's sorted keys.
        std::sort(branches.begin(), branches.end(),
                  [](const Branch& a, const Branch& b) { return a.origin < b.origin; });
        for (const Branch& b : branches)
            for (std::size_t n = 0; n < b.lowerChildren.size(); ++n) {
                if (out.floats) {
                    VdbLayout::Grid::Lower& lower = out.lowers.emplace_back();
                    lower.origin = b.lowerOrigins[n], lower.first = std::uint32_t(out.leaves.size());
                    std::uint16_t count = 0;
                    for (std::size_t w = 0; w < 64; ++w)
                        lower.words[w] = b.lowerChildren[n][w], lower.before[w] = count,
                        count += std::uint16_t(std::popcount(b.lowerChildren[n][w]));
                }
                for (std::size_t l = 0, m = countOn(b.lowerChildren[n]); l < m; ++l) {
                    if (out.floats) out.leaves.push_back(at_);
                    const Mask values = mask(512, "a leaf's values");
                    compressedValues(512, values, kind);
                }
            }
        std::sort(out.lowers.begin(), out.lowers.end(),
                  [](const auto& a, const auto& b) { return a.origin < b.origin; });
    }

    // An internal node's topology: child mask, value mask, its table of values.
    Mask internal(std::size_t size, const ValueKind& kind) {
        Mask children = mask(size, "an internal node");
        const Mask values = mask(size, "an internal node");
        compressedValues(size, values, kind);
        return children;
    }

    // io::readCompressedValues: a flag byte, 0 to 2 inactive values, perhaps a selection mask,
    // then the values themselves (only the active ones under mask compression), plain or in a
    // zip or blosc block whose declared sizes must match.
    void compressedValues(std::size_t size, const Mask& valueMask, const ValueKind& kind) {
        const std::int8_t flag = get<std::int8_t>("a node's values");
        if (flag == 2 || flag == 4 || flag == 5) skip(double(kind.bytes), "a node's inactive values");
        if (flag == 5) skip(double(kind.bytes), "a node's inactive values");
        if (flag == 3 || flag == 4 || flag == 5) skip(double(size / 8), "a node's selection mask");
        const std::size_t count =
            (compression_ & kCompressActiveMask) && flag != 6 ? countOn(valueMask) : size;
        const std::size_t bytes = count * (half_ ? kind.halfBytes : kind.bytes);
        if (half_ && count == 0) return;  // half floats: nothing is stored for no values
        if (!(compression_ & (kCompressBlosc | kCompressZip))) {
            skip(double(bytes), "a node's values");
            return;
        }
        const std::int64_t stored = get<std::int64_t>("a node's compressed values");
        if (stored <= 0) {
            if (std::uint64_t(0) - std::uint64_t(stored) != bytes)
                fail("a node's uncompressed block has the wrong size");
            skip(double(bytes), "a node's values");
            return;
        }
        need(double(stored), "a node's compressed values");
        if (compression_ & kCompressBlosc)
            bloscHeader(std::uint64_t(stored), bytes, false);  // blosc wins over zip, as in OpenVDB
        at_ += std::size_t(stored);
    }

    const unsigned char* p_ = nullptr;
    std::size_t size_, at_ = 0;
    const fs::path& path_;
    int fd_ = -1;
    std::vector<unsigned char> window_;  ///< bytes from windowAt_ on, when reading from fd_
    std::size_t windowAt_ = 0;
    std::uint32_t version_ = 0, compression_ = 0;
    bool half_ = false;
    std::size_t valueBytes_ = 4, upper_ = 0, lower_ = 0, leaves_ = 0;
    VdbLayout layout_;
    TopologyChecked topologyChecked_;
};

}  // namespace

VdbLayout checkVdbBytes(const unsigned char* data, std::size_t size, const fs::path& path) {
    return Walker(data, size, path).file();
}

VdbLayout checkVdbFile(int fd, std::size_t size, const fs::path& path, const TopologyChecked& topologyChecked) {
    return Walker(fd, size, path, topologyChecked).file();
}

}  // namespace volt
