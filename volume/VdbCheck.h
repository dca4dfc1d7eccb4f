#pragma once
// A walk over a .vdb file's bytes, the way OpenVDB's reader will take them, before OpenVDB sees
// them. OpenVDB trusts what a file says: a length read from a corrupt file is allocated or read
// into a fixed buffer as it stands (a heap overflow for a raw block longer than its node), a
// count is reserved before anything is read. This check follows the format (file versions 222
// to 224: OpenVDB 3 and later) and refuses, before anything is allocated, every string, count,
// compressed block and node that does not fit in the bytes present or in memory; transforms that
// are not finite or are singular; tile flags that are not 0 or 1; node origins that are not
// aligned or repeat; and grid types other than trees of numbers and vectors in the standard
// 5-4-3 configuration.
//
//   volt::VdbLayout layout = volt::checkVdbBytes(data, size, "in.vdb");  // throws VolumeError "in.vdb: ..."
//   volt::VdbLayout layout = volt::checkVdbFile(fd, size, "in.vdb");     // the same, read from a file
//
// It returns where each float grid's leaves keep their values (volume/DeferredLeaves.h reads
// them from there when they are first asked for). checkVdbFile reads the file 64 KiB at a
// time, for a file that is not read whole afterwards: neither all of it in memory at once nor
// a mapping of each page.

#include <openvdb/openvdb.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace volt {

struct VdbLayout {
    std::uint32_t fileVersion = 0;
    openvdb::VersionId libraryVersion;
    struct Grid {
        std::string name;
        bool floats = false;            ///< a float tree
        bool colors = false;            ///< a vec3s tree
        bool instance = false;          ///< sharing another grid's tree: no leaves listed
        bool half = false;              ///< values stored as half floats
        std::uint32_t compression = 0;  ///< OpenVDB's flags (zip, active mask, blosc)
        std::uint64_t start = 0;        ///< where its compression flags, metadata, transform and tree begin
        /// Each leaf's values in the file (the offset of their copy of the value mask), in the
        /// order OpenVDB reads them.
        std::vector<std::uint64_t> leaves;
        /// Each lower internal node's origin and the index of its first leaf, sorted by origin;
        /// its leaves follow in the order of its child mask, of whose 64 words `before` counts
        /// the children in the words before each.
        struct Lower {
            openvdb::Coord origin;
            std::uint32_t first;
            std::array<std::uint16_t, 64> before;
            std::uint64_t words[64];
        };
        std::vector<Lower> lowers;
    };
    std::vector<Grid> grids;  ///< in file order; an instance grid has no leaves of its own
};

/// Called by checkVdbFile once a float grid's compression flags, metadata, transform and
/// topology - what OpenVDB's readTopology reads - are checked and its nodes fit in memory, before
/// the walk over its leaves' values: a reader may read that topology meanwhile. The grid's
/// leaves and lower nodes are not listed yet; both references last only for the call.
using TopologyChecked = std::function<void(const VdbLayout& layout, const VdbLayout::Grid& grid)>;

VdbLayout checkVdbBytes(const unsigned char* data, std::size_t size, const std::filesystem::path& path);
VdbLayout checkVdbFile(int fd, std::size_t size, const std::filesystem::path& path,
                       const TopologyChecked& topologyChecked = {});

}  // namespace volt
