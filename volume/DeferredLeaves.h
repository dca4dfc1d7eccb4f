#pragma once
// The leaf values of a float grid left in its file until they are asked for. readVolume(path,
// ReadMode::Deferred) reads a grid's topology and tiles only (OpenVDB's delayed loading) and
// gives the volume one of these: the renderer then decompresses only the leaves its rays reach,
// on the threads that reach them. At 2048^3 an armadillo's level set is ready to render in a
// tenth of the time of a whole read (docs/performance.md).
//
//   const float* v = volume.deferred->values(lowerNode, tableIndex);  // 512 values, x slowest
//
// The values are read from Volt's own mapping of the file, whose bytes volume/VdbCheck.h has
// checked, through OpenVDB's io::readCompressedValues: never through the grid's out-of-core
// leaves, whose loading OpenVDB does not undo when a corrupt block throws. A leaf is read once
// and kept; values that are not finite numbers become the background, with a notice. The file
// must not be rewritten in place while the volume lives (Volt's own writes replace files whole).

#include "volume/MappedFile.h"
#include "volume/VdbCheck.h"

#include "volume/ValueHistogram.h"

#include <openvdb/openvdb.h>

#include <atomic>
#include <filesystem>
#include <memory>
#include <mutex>
#include <vector>

namespace volt {

class DeferredLeaves {
public:
    /// Leaves' values held by number, each read the first time it is asked for; safe from any
    /// thread. DeferredLeaves keeps one for values(); a caller may keep its own and let leaves go.
    /// The values lie in chunks of 1024 leaves (2 MiB, on transparent huge pages: util/HugePages.h),
    /// handed out in the order leaves are read: a 2048^3 level set's render reads 140,000 leaves,
    /// and one page fault per 4 KiB of them was a third of its CPU on a virtual machine.
    class Held {
    public:
        explicit Held(std::size_t leaves);
        ~Held();
        Held(const Held&) = delete;
        Held& operator=(const Held&) = delete;
        /// The leaf's values, read from `from` if not held (a thread asking for a leaf that
        /// another is reading waits for it).
        const float* get(const DeferredLeaves& from, std::size_t leaf);
        /// Frees the leaf's values for another leaf: no one may still read them. A later get()
        /// reads them again.
        void drop(std::size_t leaf);
        /// How many leaves are held.
        std::size_t count() const { return count_.load(std::memory_order_relaxed); }

    private:
        static constexpr std::size_t kChunk = 1024;  ///< leaves in a chunk of 2 MiB
        float* place();                              ///< room for a leaf's 512 values
        void giveBack(float* values);                ///< to the free places
        std::unique_ptr<std::atomic<float*>[]> values_;  ///< per leaf: its values, null, or a mark while read
        std::size_t size_;
        std::atomic<std::size_t> count_{0};
        std::size_t chunkLeaves_;                        ///< leaves a chunk: kChunk, or fewer for few leaves
        std::size_t chunkCount_;
        std::unique_ptr<std::atomic<float*>[]> chunks_;  ///< allocated as places are first taken
        std::atomic<std::size_t> taken_{0};              ///< places handed out from the chunks
        std::mutex freeMutex_;
        std::vector<float*> free_;  ///< dropped leaves' places
        std::atomic<std::size_t> freeCount_{0};
    };

    using Lower = openvdb::FloatTree::RootNodeType::ChildNodeType::ChildNodeType;  ///< 16^3 leaves

    DeferredLeaves(std::shared_ptr<const MappedFile> file, const VdbLayout& layout,
                   const VdbLayout::Grid& grid, float background, std::filesystem::path path);
    ~DeferredLeaves();
    DeferredLeaves(const DeferredLeaves&) = delete;
    DeferredLeaves& operator=(const DeferredLeaves&) = delete;

    std::size_t leafCount() const { return grid_.leaves.size(); }
    /// The number of the leaf that is child n (a table index) of a lower internal node of the grid.
    std::size_t index(const Lower& node, openvdb::Index n) const;
    /// The values of leaf `index(node, n)`, read the first time and kept. Safe to call from any
    /// thread. Throws VolumeError naming the file where its bytes are corrupt.
    const float* values(const Lower& node, openvdb::Index n) const;
    /// The values of a leaf read into out (512 floats), not kept.
    void read(std::size_t leaf, float* out) const;
    /// The least and greatest active values of the grid (its tiles' and its leaves', reading
    /// every leaf, in parallel), as FloatGrid::evalMinMax gives them for a grid read whole.
    void evalMinMax(const openvdb::FloatGrid& grid, float& lo, float& hi) const;
    /// The active values' histogram over [lo, hi] (volume/ValueHistogram.h), read as evalMinMax reads.
    ValueHistogram histogram(const openvdb::FloatGrid& grid, double lo, double hi) const;
    /// Bytes of the leaves kept so far.
    std::size_t bytes() const { return kept_.count() * 512 * sizeof(float); }

private:
    std::shared_ptr<const MappedFile> file_;
    VdbLayout::Grid grid_;
    openvdb::VersionId libraryVersion_;
    std::uint32_t fileVersion_;
    float background_;
    std::filesystem::path path_;
    mutable Held kept_;                              ///< for values()
    mutable std::atomic<std::size_t> bytesRead_{0};  ///< of the file
    mutable std::atomic<bool> noticed_{false};
};

}  // namespace volt
