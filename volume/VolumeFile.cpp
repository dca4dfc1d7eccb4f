#include "volume/VolumeFile.h"

#include "util/AtomicFile.h"
#include "util/HugePages.h"
#include "util/WholeFile.h"
#include "volume/DeferredLeaves.h"
#include "util/InputChecks.h"
#include "volume/MappedFile.h"
#include "util/Progress.h"
#include "util/QuietStderr.h"
#include "volume/VdbCheck.h"

#include <openvdb/io/File.h>
#include <openvdb/io/Stream.h>
#include <openvdb/tree/LeafManager.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <sys/mman.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <fstream>
#include <istream>
#include <mutex>
#include <optional>
#include <system_error>
#include <thread>
#include <vector>

namespace volt {
namespace fs = std::filesystem;

namespace {

constexpr const char* kDensityName = "density";
constexpr const char* kColorName = "color";
constexpr const char* kPrefix = "volt:";

[[noreturn]] void fail(const fs::path& path, const std::string& what) {
    throw VolumeError(path.string() + ": " + what);
}

// OpenVDB's messages carry a type prefix ("IoError: ") that says nothing to a user.
std::string reason(const std::exception& e) {
    std::string text = e.what();
    if (auto colon = text.find("Error: "); colon != std::string::npos && colon < 20)
        text = text.substr(colon + 7);
    return plain(text);
}

bool hasVdbMagic(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    int32_t magic = 0;
    in.read(reinterpret_cast<char*>(&magic), sizeof(magic));
    return in && magic == openvdb::OPENVDB_MAGIC;
}

// A read-only, seekable stream buffer over a mapped file, handed to the stream a window at a
// time: the pages a window has left behind are given back, so that the file's pages and the
// grid read from them are not both held whole (a seek back maps them in again from the file).
class MemoryBuffer : public std::streambuf {
public:
    MemoryBuffer(char* data, std::size_t size) : data_(data), size_(size) { window(0); }

protected:
    int_type underflow() override {
        const std::size_t at = static_cast<std::size_t>(gptr() - data_);
        if (at >= size_) return traits_type::eof();
        window(at);
        return traits_type::to_int_type(*gptr());
    }
    pos_type seekoff(off_type off, std::ios_base::seekdir dir, std::ios_base::openmode) override {
        const off_type base = dir == std::ios_base::beg   ? 0
                              : dir == std::ios_base::cur ? gptr() - data_
                                                          : off_type(size_);
        if (off < -base || off > off_type(size_) - base) return pos_type(off_type(-1));
        window(static_cast<std::size_t>(base + off));
        return pos_type(base + off);
    }
    pos_type seekpos(pos_type pos, std::ios_base::openmode which) override {
        return seekoff(off_type(pos), std::ios_base::beg, which);
    }

private:
    static constexpr std::size_t kWindow = std::size_t(8) << 20;
    void window(std::size_t at) {
        // Pages wholly a window behind are read.
        const std::size_t page = static_cast<std::size_t>(::sysconf(_SC_PAGESIZE));
        if (at > released_ + 2 * kWindow) {
            const std::size_t upTo = (at - kWindow) / page * page;
            ::madvise(data_ + released_, upTo - released_, MADV_DONTNEED);
            released_ = upTo;
        }
        released_ = std::min(released_, at / page * page);  // a seek back: those are mapped again
        setg(data_, data_ + at, data_ + std::min(size_, at + kWindow));
    }
    char* data_;
    std::size_t size_, released_ = 0;
};

void storeMetadata(const Volume& v, openvdb::GridBase& grid) {
    grid.insertMeta(std::string(kPrefix) + "kind", openvdb::StringMetadata(toString(v.kind)));
    if (v.kind == VolumeKind::Sampled) {
        grid.insertMeta(std::string(kPrefix) + "filter", openvdb::StringMetadata(v.filter));
        grid.insertMeta(std::string(kPrefix) + "filter_radius", openvdb::DoubleMetadata(v.filterRadius));
    }
    if (v.valueRange)
        grid.insertMeta(std::string(kPrefix) + "value_range", openvdb::Vec2DMetadata(*v.valueRange));
    for (const auto& [key, value] : v.extra)
        if (!grid[kPrefix + key])  // the typed entries above win
            grid.insertMeta(kPrefix + key, openvdb::StringMetadata(value));
}

// Non-finite values (from another tool, or a damaged file) become the background, inactive, with
// a notice: nothing downstream meets a NaN or an infinity. A non-finite background is refused.
// Without `leaves`, the tiles only (deferred leaves are cleaned as they are read).
template <typename GridT>
void clearNonFinite(GridT& grid, const fs::path& path, const char* what, bool leaves = true) {
    using Value = typename GridT::ValueType;
    auto finite = [](const Value& v) {
        if constexpr (std::is_floating_point_v<Value>)
            return std::isfinite(v);
        else
            return allFinite(v);
    };
    const Value background = grid.background();
    if (!finite(background))
        fail(path, std::string("the ") + what + " grid's background is not a finite number");
    std::atomic<std::size_t> cleared{0};
    if (leaves)
        openvdb::tree::LeafManager<typename GridT::TreeType>(grid.tree())
            .foreach ([&](auto& leaf, std::size_t) {
                std::size_t n = 0;
                for (auto it = leaf.beginValueAll(); it; ++it)
                    if (!finite(*it)) it.setValue(background), it.setValueOff(), ++n;
                cleared += n;
            });
    // The root's and the internal nodes' tiles, node by node in parallel (a level set's lower
    // nodes hold most of the tiles: millions at 2048^3, which the tree's own tile iterator walked
    // on one thread in a tenth of the time to a first pixel).
    auto clearTiles = [&](auto& node) {
        std::size_t n = 0;
        for (auto it = node.beginValueAll(); it; ++it)
            if (!finite(*it)) it.setValue(background), it.setValueOff(), ++n;
        cleared += n;
    };
    using Root = typename GridT::TreeType::RootNodeType;
    using Upper = typename Root::ChildNodeType;
    using Lower = typename Upper::ChildNodeType;
    clearTiles(grid.tree().root());
    std::vector<Upper*> uppers;
    std::vector<Lower*> lowers;
    grid.tree().getNodes(uppers);
    grid.tree().getNodes(lowers);
    for (Upper* node : uppers) clearTiles(*node);
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, lowers.size()), [&](const tbb::blocked_range<std::size_t>& r) {
        for (std::size_t i = r.begin(); i != r.end(); ++i) clearTiles(*lowers[i]);
    });
    if (cleared)
        notice(path.string() + ": " + std::to_string(cleared.load()) + " " + what +
               " values are not finite numbers (NaN or infinity); they are left empty");
}

void loadMetadata(const openvdb::GridBase& grid, Volume& v) {
    v.kind = grid.getGridClass() == openvdb::GRID_LEVEL_SET ? VolumeKind::LevelSet : VolumeKind::Scalar;
    for (auto it = grid.beginMeta(); it != grid.endMeta(); ++it) {
        const std::string& name = it->first;
        if (name.rfind(kPrefix, 0) != 0) continue;
        const std::string key = name.substr(std::char_traits<char>::length(kPrefix));
        const openvdb::Metadata& meta = *it->second;
        auto typed = [&](const openvdb::Name& type) {
            if (meta.typeName() != type)
                throw VolumeError("metadata " + name + " is a " + meta.typeName() + ", not a " + type);
        };
        if (key == "kind") {
            typed(openvdb::StringMetadata::staticTypeName());
            v.kind = volumeKindFromString(meta.str());
        } else if (key == "filter") {
            typed(openvdb::StringMetadata::staticTypeName());
            v.filter = meta.str();
        } else if (key == "filter_radius") {
            typed(openvdb::DoubleMetadata::staticTypeName());
            v.filterRadius = static_cast<const openvdb::DoubleMetadata&>(meta).value();
            if (!std::isfinite(v.filterRadius))
                throw VolumeError("metadata " + name + " is not a finite number");
        } else if (key == "value_range") {
            typed(openvdb::Vec2DMetadata::staticTypeName());
            v.valueRange = static_cast<const openvdb::Vec2DMetadata&>(meta).value();
            if (!allFinite(*v.valueRange)) throw VolumeError("metadata " + name + " is not finite");
        } else {
            v.extra[key] = meta.str();
        }
    }
}

}  // namespace

void initializeOpenVDB() {
    static std::once_flag once;
    std::call_once(once, [] { openvdb::initialize(); });
}

namespace {

// The grids of a checked file: all read through the mapping, or (deferred) the density's
// topology only, its leaves left to DeferredLeaves, and the color grid whole.
struct ReadGrids {
    openvdb::FloatGrid::Ptr density;
    openvdb::Vec3SGrid::Ptr color;
};

// Without a grid named "density", the first float grid.
ReadGrids pick(const openvdb::GridPtrVec& grids) {
    ReadGrids r;
    openvdb::FloatGrid::Ptr firstFloat;
    for (const auto& grid : grids) {
        if (auto f = openvdb::gridPtrCast<openvdb::FloatGrid>(grid)) {
            if (grid->getName() == kDensityName && !r.density)
                r.density = f;
            else if (!firstFloat)
                firstFloat = f;
        } else if (auto c = openvdb::gridPtrCast<openvdb::Vec3SGrid>(grid);
                   c && grid->getName() == kColorName && !r.color) {
            r.color = c;
        }
    }
    if (!r.density) r.density = firstFloat;
    return r;
}

ReadGrids readMapped(const MappedFile& mapped) {
    MemoryBuffer buffer(mapped.data(), mapped.size());
    std::istream in(&buffer);
    // A read past the end throws at once, before OpenVDB can take garbage for a length.
    in.exceptions(std::ios::failbit | std::ios::badbit);
    return pick(*openvdb::io::Stream(in, /*delayLoad=*/false).getGrids());
}

// The color grid pick() takes from a whole read, or null.
const VdbLayout::Grid* colorGrid(const VdbLayout& layout) {
    for (const VdbLayout::Grid& g : layout.grids)
        if (g.colors && g.name == kColorName) return &g;
    return nullptr;
}

// The grid a deferred read takes - named density, else the first float grid, as pick() takes
// from a whole read - or null where the file is read whole: no float grid, an instance grid
// (sharing another's leaves), another grid of its name, or a color grid that is an instance.
const VdbLayout::Grid* deferredGrid(const VdbLayout& layout) {
    const VdbLayout::Grid* density = nullptr;
    for (const VdbLayout::Grid& g : layout.grids)
        if (g.floats && g.name == kDensityName) {
            density = &g;
            break;
        }
    for (const VdbLayout::Grid& g : layout.grids)
        if (!density && g.floats) density = &g;
    if (!density || density->instance) return nullptr;
    for (const VdbLayout::Grid& g : layout.grids)
        if (&g != density && g.name == density->name) return nullptr;
    if (const VdbLayout::Grid* color = colorGrid(layout); color && color->instance) return nullptr;
    return density;
}

// A checked grid's metadata, transform and tree, read by OpenVDB from the mapping as its file
// reader would (compression flags, metadata, transform, tree). A float grid's leaves are read
// without their values (`values` false): readTopology makes each leaf without them (OpenVDB's
// PartialCreate), for DeferredLeaves to read. OpenVDB's delayed loading took longer (a record per
// leaf) and mapped the file a second time, 15 of a 1024^3 render's 97 MB. A color grid is read
// whole: colors are looked up through OpenVDB's accessors.
template <typename GridT>
typename GridT::Ptr readGridAt(const MappedFile& mapped, const VdbLayout& layout, const VdbLayout::Grid& g,
                               bool values) {
    MemoryBuffer buffer(mapped.data(), mapped.size());
    std::istream in(&buffer);
    in.exceptions(std::ios::failbit | std::ios::badbit);
    in.seekg(std::streamoff(g.start));
    openvdb::io::setVersion(in, layout.libraryVersion, layout.fileVersion);
    std::uint32_t compression = 0;
    in.read(reinterpret_cast<char*>(&compression), sizeof compression);
    openvdb::io::setDataCompression(in, compression);
    typename GridT::Ptr grid = GridT::create();
    grid->readMeta(in);
    grid->removeMeta(openvdb::GridBase::META_FILE_DELAYED_LOAD);
    grid->setName(g.name);
    grid->setSaveFloatAsHalf(g.half);
    grid->readTransform(in);
    grid->readTopology(in);
    if (values) grid->readBuffers(in);
    ::madvise(mapped.data(), mapped.size(),
              MADV_DONTNEED);  // the pages read: DeferredLeaves maps what it needs
    return grid;
}
openvdb::FloatGrid::Ptr readTopology(const MappedFile& mapped, const VdbLayout& layout,
                                     const VdbLayout::Grid& g) {
    return readGridAt<openvdb::FloatGrid>(mapped, layout, g, false);
}

// readTopology on a thread of its own, started when the check has passed the first float
// grid's topology (the grid most files read deferred), so that OpenVDB builds the tree while the
// check walks the leaves' values (at 2048^3 the check reads 190 MB): its result is taken for
// the grid the finished check picks, if that is the one it read.
class EarlyTopology {
public:
    explicit EarlyTopology(const MappedFile& mapped) : mapped_(mapped) {}
    ~EarlyTopology() { finish(); }
    EarlyTopology(const EarlyTopology&) = delete;
    EarlyTopology& operator=(const EarlyTopology&) = delete;

    void start(const VdbLayout& layout, const VdbLayout::Grid& g) {
        if (thread_.joinable()) return;  // the first float grid only
        layout_.fileVersion = layout.fileVersion, layout_.libraryVersion = layout.libraryVersion;
        grid_ = g;
        try {
            thread_ = std::thread([this] {
                threadHeapOnHugePages();  // where OpenVDB puts the tree's nodes
                try {
                    read_ = readTopology(mapped_, layout_, grid_);
                } catch (...) {
                    error_ = std::current_exception();
                }
            });
        } catch (const std::system_error&) {  // no thread to be had: take() reads it
        }
    }
    /// Waits for the early read, if any.
    void finish() {
        if (thread_.joinable()) thread_.join();
    }
    /// g's topology: the one read early (what it threw, rethrown), or read now.
    openvdb::FloatGrid::Ptr take(const VdbLayout& layout, const VdbLayout::Grid& g) {
        finish();
        if (grid_.start != g.start || !(read_ || error_)) return readTopology(mapped_, layout, g);
        if (error_) std::rethrow_exception(error_);
        return read_;
    }

private:
    const MappedFile& mapped_;
    VdbLayout layout_;
    VdbLayout::Grid grid_;
    openvdb::FloatGrid::Ptr read_;
    std::exception_ptr error_;
    std::thread thread_;
};

}  // namespace

Volume readVolume(const fs::path& path, ReadMode mode) {
    initializeOpenVDB();
    std::error_code ec;
    if (const std::string why = notAFile(path); !why.empty())
        fail(path, why == "is a directory" ? "is a directory, not a VDB file" : why);
    if (!hasVdbMagic(path)) fail(path, "not a VDB file");

    Volume v;
    const bool deferred = mode == ReadMode::Deferred;
    auto mapped = std::make_shared<const MappedFile>(path, /*populate=*/!deferred);
    std::optional<QuietStderr> quietEarly;  // OpenVDB's warnings, from the early read on
    EarlyTopology early(*mapped);          // (joined before quietEarly ends)
    const VdbLayout layout =
        deferred ? checkVdbFile(mapped->fd(), mapped->size(), path,
                                [&](const VdbLayout& l, const VdbLayout::Grid& g) {
                                    if (!quietEarly) quietEarly.emplace();
                                    early.start(l, g);
                                })
                 : checkVdbBytes(reinterpret_cast<const unsigned char*>(mapped->data()), mapped->size(), path);
    const VdbLayout::Grid* own = deferred ? deferredGrid(layout) : nullptr;
    if (deferred && !own) {
        early.finish();
        quietEarly.reset();
        return readVolume(path, ReadMode::Whole);
    }
    ReadGrids grids;
    try {
        const QuietStderr quiet;  // OpenVDB's warnings: Volt's message says what matters
        if (!deferred) {
            grids = readMapped(*mapped);
        } else {
            grids.density = early.take(layout, *own);
            if (const VdbLayout::Grid* color = colorGrid(layout))
                grids.color = readGridAt<openvdb::Vec3SGrid>(*mapped, layout, *color, true);
        }
    } catch (const VolumeError& e) {
        fail(path, e.what());
    } catch (const std::ios_base::failure&) {
        fail(path, "truncated VDB file (it ends in the middle of a grid)");
    } catch (const std::exception& e) {
        fail(path, "truncated or corrupt VDB file (" + reason(e) + ")");
    }
    quietEarly.reset();  // (the early read is over: taken)
    v.density = grids.density;
    v.color = grids.color;
    if (!v.density) fail(path, "has no density grid (no float grid at all)");
    if (deferred && own->leaves.size() != v.density->tree().leafCount())
        fail(path, "corrupt VDB file (its leaves and its topology disagree)");
    try {
        loadMetadata(*v.density, v);
        clearNonFinite(*v.density, path, "density", /*leaves=*/!deferred);
        if (v.color) clearNonFinite(*v.color, path, "color");
        if (v.color && v.color->transform() != v.density->transform())
            v.color->setTransform(v.density->transformPtr());
        v.validate();
    } catch (const VolumeError& e) {
        fail(path, e.what());
    } catch (const std::exception& e) {
        fail(path, "corrupt VDB file (" + reason(e) + ")");
    }
    if (deferred)
        v.deferred =
            std::make_shared<const DeferredLeaves>(mapped, layout, *own, v.density->background(), path);
    return v;
}

void writeVolume(const Volume& volume, const fs::path& path) {
    initializeOpenVDB();
    volume.validate();

    // Shallow copies share the trees; their metadata is rewritten from what the Volume says.
    openvdb::FloatGrid::Ptr density = volume.density->copy();
    density->clearMetadata();
    density->setName(kDensityName);
    density->setGridClass(volume.kind == VolumeKind::LevelSet  ? openvdb::GRID_LEVEL_SET
                          : volume.kind == VolumeKind::Sampled ? openvdb::GRID_FOG_VOLUME
                                                               : openvdb::GRID_UNKNOWN);
    storeMetadata(volume, *density);
    openvdb::GridPtrVec grids{density};
    if (volume.color) {
        openvdb::Vec3SGrid::Ptr color = volume.color->copy();
        color->clearMetadata();
        color->setName(kColorName);
        grids.push_back(color);
    }

    const fs::path tmp = temporaryBeside(path);
    try {
        openvdb::io::File file(tmp.string());
        file.write(grids);
        file.close();
    } catch (const std::exception& e) {
        discardTemporary(tmp);
        fail(path, "cannot write (" + reason(e) + ")");
    }
    commitTemporary(tmp, path);
}

}  // namespace volt
