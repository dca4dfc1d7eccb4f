#include "volume/DeferredLeaves.h"

#include "util/HugePages.h"
#include "util/MemoryBudget.h"
#include "util/Progress.h"

#include <openvdb/io/Compression.h>
#include <tbb/parallel_reduce.h>
#include <tbb/blocked_range.h>

#include <sys/mman.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <istream>
#include <limits>
#include <stdexcept>
#include <streambuf>
#include <thread>
#include <utility>

namespace volt {

namespace {

// A stream over the bytes of a mapping from an offset on: reading past its end fails.
class SpanBuffer : public std::streambuf {
public:
    SpanBuffer(const char* begin, const char* end) {
        char* b = const_cast<char*>(begin);  // only read
        setg(b, b, const_cast<char*>(end));
    }
};

}  // namespace

DeferredLeaves::DeferredLeaves(std::shared_ptr<const MappedFile> file, const VdbLayout& layout,
                               const VdbLayout::Grid& grid, float background, std::filesystem::path path)
    : file_(std::move(file)),
      grid_(grid),
      libraryVersion_(layout.libraryVersion),
      fileVersion_(layout.fileVersion),
      background_(background),
      path_(std::move(path)),
      kept_(grid_.leaves.size()) {}

DeferredLeaves::~DeferredLeaves() = default;

namespace {

// What a leaf's entry holds while one thread reads its values (an address no values have).
float* reading() {
    static float marker;
    return &marker;
}

constexpr std::size_t kValues = 512;  // a leaf's

}  // namespace

// Chunks of 2 MiB where there may be more than 4 of them, else of 64 KiB: a small volume keeps
// little more than what it reads.
DeferredLeaves::Held::Held(std::size_t leaves)
    : values_(new std::atomic<float*>[leaves]),
      size_(leaves),
      chunkLeaves_(leaves >= 4 * kChunk ? kChunk : kChunk / 32),
      chunkCount_((leaves + chunkLeaves_ - 1) / chunkLeaves_),
      chunks_(new std::atomic<float*>[chunkCount_]) {
    for (std::size_t i = 0; i < size_; ++i) values_[i].store(nullptr, std::memory_order_relaxed);
    for (std::size_t c = 0; c < chunkCount_; ++c)
        chunks_[c].store(nullptr, std::memory_order_relaxed);
}

DeferredLeaves::Held::~Held() {
    for (std::size_t c = 0; c < chunkCount_; ++c)
        if (float* chunk = chunks_[c].load(std::memory_order_relaxed))
            HugePageAllocator<float>().deallocate(chunk, chunkLeaves_ * kValues);
}

float* DeferredLeaves::Held::place() {
    for (;;) {
        if (freeCount_.load(std::memory_order_acquire) > 0) {
            const std::lock_guard lock(freeMutex_);
            if (!free_.empty()) {
                float* p = free_.back();
                free_.pop_back();
                freeCount_.store(free_.size(), std::memory_order_release);
                return p;
            }
        }
        // Every place handed out holds a leaf's values, is being read into or is free, so the
        // leaves' number of them is enough: past it, one is on its way to the free list.
        std::size_t n = taken_.load(std::memory_order_relaxed);
        while (n < size_ && !taken_.compare_exchange_weak(n, n + 1, std::memory_order_relaxed)) {}
        if (n >= size_) {
            std::this_thread::yield();
            continue;
        }
        std::atomic<float*>& chunk = chunks_[n / chunkLeaves_];
        float* c = chunk.load(std::memory_order_acquire);
        if (!c) {
            float* fresh = HugePageAllocator<float>().allocate(chunkLeaves_ * kValues);
            if (chunk.compare_exchange_strong(c, fresh, std::memory_order_acq_rel))
                c = fresh;
            else  // another thread's came first
                HugePageAllocator<float>().deallocate(fresh, chunkLeaves_ * kValues);
        }
        return c + (n % chunkLeaves_) * kValues;
    }
}

void DeferredLeaves::Held::giveBack(float* values) {
    const std::lock_guard lock(freeMutex_);
    free_.push_back(values);
    freeCount_.store(free_.size(), std::memory_order_release);
}

const float* DeferredLeaves::Held::get(const DeferredLeaves& from, std::size_t leaf) {
    std::atomic<float*>& entry = values_[leaf];
    float* v = entry.load(std::memory_order_acquire);
    for (;;) {
        if (v == reading()) {  // another thread's: wait for it
            entry.wait(v, std::memory_order_acquire);
            v = entry.load(std::memory_order_acquire);
        } else if (v) {
            return v;
        } else if (entry.compare_exchange_weak(v, reading(), std::memory_order_acquire)) {
            break;
        }
    }
    float* values = nullptr;
    try {
        values = place();
        from.read(leaf, values);
    } catch (...) {  // not held: whoever asks next tries again (and fails the same way)
        if (values) giveBack(values);
        entry.store(nullptr, std::memory_order_release);
        entry.notify_all();
        throw;
    }
    count_.fetch_add(1, std::memory_order_relaxed);
    entry.store(values, std::memory_order_release);
    entry.notify_all();
    return values;
}

void DeferredLeaves::Held::drop(std::size_t leaf) {
    float* v = values_[leaf].load(std::memory_order_acquire);
    if (!v || v == reading() || !values_[leaf].compare_exchange_strong(v, nullptr, std::memory_order_acq_rel))
        return;
    count_.fetch_sub(1, std::memory_order_relaxed);
    giveBack(v);
}

std::size_t DeferredLeaves::index(const Lower& node, openvdb::Index n) const {
    const auto at = std::lower_bound(
        grid_.lowers.begin(), grid_.lowers.end(), node.origin(),
        [](const VdbLayout::Grid::Lower& l, const openvdb::Coord& o) { return l.origin < o; });
    // Its place among the node's children, by the file's child mask (the same bytes as the grid's).
    const std::uint64_t bit = std::uint64_t(1) << (n & 63);
    if (at == grid_.lowers.end() || at->origin != node.origin() || !(at->words[n >> 6] & bit) ||
        !node.isChildMaskOn(n))
        throw VolumeError(path_.string() + ": corrupt VDB file (a leaf at " +
                          std::to_string(node.origin()[0]) + ", " + std::to_string(node.origin()[1]) + ", " +
                          std::to_string(node.origin()[2]) + " is not where the file's topology puts it)");
    const std::size_t leaf =
        at->first + at->before[n >> 6] + std::size_t(std::popcount(at->words[n >> 6] & (bit - 1)));
    if (leaf >= grid_.leaves.size())
        throw VolumeError(path_.string() + ": corrupt VDB file (more leaves than values)");
    return leaf;
}

const float* DeferredLeaves::values(const Lower& node, openvdb::Index n) const {
    return kept_.get(*this, index(node, n));
}

void DeferredLeaves::read(std::size_t leaf, float* values) const {
    if (leaf >= grid_.leaves.size()) throw std::out_of_range("no such leaf");
    const std::size_t end = leaf + 1 < grid_.leaves.size() ? grid_.leaves[leaf + 1] : file_->size();
    const std::size_t size = end - grid_.leaves[leaf];
    const std::size_t before = bytesRead_.fetch_add(size, std::memory_order_relaxed);
    // blosc dereferences a null buffer where its own allocation fails: each megabyte of leaves is
    // read only where the address space has room for it decompressed and more.
    constexpr std::size_t kProbe = std::size_t(1) << 20, kRoom = std::size_t(64) << 20;
    if ((before == 0 || before / kProbe != (before + size) / kProbe) && !addressSpaceRoom(kRoom))
        throw VolumeError(path_.string() + ": not enough memory left to read its values (" +
                          formatGiB(double(before)) + " of the file read; the process may use " +
                          formatGiB(defaultMemoryLimit() / 0.8) + ")");
    try {
        SpanBuffer buffer(file_->data() + grid_.leaves[leaf], file_->data() + file_->size());
        std::istream in(&buffer);
        in.exceptions(std::ios::failbit | std::ios::badbit);
        openvdb::io::setVersion(in, libraryVersion_, fileVersion_);
        openvdb::io::setDataCompression(in, grid_.compression);
        openvdb::io::setGridBackgroundValuePtr(in, &background_);
        openvdb::util::NodeMask<3> mask;
        mask.load(in);
        openvdb::io::readCompressedValues(in, values, 512, mask, grid_.half);
    } catch (const std::exception&) {
        throw VolumeError(path_.string() + ": corrupt VDB file (the values of leaf " + std::to_string(leaf) +
                          " cannot be read)");
    }
    bool clean = true;
    for (int i = 0; i < 512; ++i) clean &= std::isfinite(values[i]);
    if (!clean) {
        for (int i = 0; i < 512; ++i)
            if (!std::isfinite(values[i])) values[i] = background_;
        if (!noticed_.exchange(true))
            notice(path_.string() +
                   ": density values that are not finite numbers (NaN or infinity) are left empty");
    }
    // The mapping's pages, once read, count as the process's memory: every 4 MiB of leaves read,
    // give them all back (a leaf read later maps its pages in again from the page cache): with
    // fault-around a leaf of 1-2 KiB maps up to 64 KiB, so 8 MiB of leaves held 22-31 MB of the
    // file. A 2048 level set's render at 1500x1500 peaked at 492 MB and took 0.68 s at 4 MiB,
    // 493 MB and 0.75 s at 1 MiB (each fault a few microseconds), 512 MB and 0.66 s at 16 MiB,
    // 618 MB and 0.65 s never giving them back.
    constexpr std::size_t kDrop = std::size_t(1) << 22;
    if (before / kDrop != (before + size) / kDrop)
        ::madvise(file_->data(), file_->size(), MADV_DONTNEED);
}

ValueHistogram DeferredLeaves::histogram(const openvdb::FloatGrid& grid, double lo, double hi) const {
    std::vector<const Lower*> nodes;
    grid.tree().getNodes(nodes);
    ValueHistogram h = tbb::parallel_reduce(
        tbb::blocked_range<std::size_t>(0, nodes.size()), ValueHistogram(lo, hi),
        [&](const tbb::blocked_range<std::size_t>& b, ValueHistogram acc) {
            for (std::size_t i = b.begin(); i != b.end(); ++i)
                for (auto child = nodes[i]->cbeginChildOn(); child; ++child) {
                    const float* v = values(*nodes[i], child.pos());
                    for (auto on = child->getValueMask().beginOn(); on; ++on) acc.add(v[on.pos()]);
                }
            return acc;
        },
        [](ValueHistogram a, const ValueHistogram& b) {
            a.merge(b);
            return a;
        });
    auto tiles = grid.tree().cbeginValueOn();
    tiles.setMaxDepth(openvdb::FloatTree::RootNodeType::LEVEL - 1);  // tiles only
    for (; tiles; ++tiles) h.add(*tiles, tiles.getVoxelCount());
    return h;
}

void DeferredLeaves::evalMinMax(const openvdb::FloatGrid& grid, float& lo, float& hi) const {
    constexpr float kInf = std::numeric_limits<float>::infinity();
    std::vector<const Lower*> nodes;
    grid.tree().getNodes(nodes);
    using Range = std::pair<float, float>;
    Range r = tbb::parallel_reduce(
        tbb::blocked_range<std::size_t>(0, nodes.size()), Range(kInf, -kInf),
        [&](const tbb::blocked_range<std::size_t>& b, Range acc) {
            for (std::size_t i = b.begin(); i != b.end(); ++i)
                for (auto child = nodes[i]->cbeginChildOn(); child; ++child) {
                    const float* v = values(*nodes[i], child.pos());
                    for (auto on = child->getValueMask().beginOn(); on; ++on)
                        acc.first = std::min(acc.first, v[on.pos()]),
                        acc.second = std::max(acc.second, v[on.pos()]);
                }
            return acc;
        },
        [](Range a, const Range& b) {
            return Range(std::min(a.first, b.first), std::max(a.second, b.second));
        });
    auto tiles = grid.tree().cbeginValueOn();
    tiles.setMaxDepth(openvdb::FloatTree::RootNodeType::LEVEL - 1);  // tiles only: the leaves are above
    for (; tiles; ++tiles) r.first = std::min(r.first, *tiles), r.second = std::max(r.second, *tiles);
    if (r.first > r.second) r = Range(0.0f, 0.0f);  // no active values: as OpenVDB gives it
    lo = r.first, hi = r.second;
}

}  // namespace volt
