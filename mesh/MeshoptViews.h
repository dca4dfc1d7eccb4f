#pragma once
// Decoding the buffer views of glTF's EXT_meshopt_compression (meshoptimizer's codecs, Debian's
// libmeshoptimizer-dev): vertex attributes, triangle indices and index sequences, with the
// octahedral, quaternion and exponential filters undone.
//
//   volt::MeshoptView v{bytes, size, count, stride, "ATTRIBUTES", "NONE"};
//   std::vector<unsigned char> data = volt::decodeMeshopt(v);   // count * stride bytes

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace volt {

struct MeshoptView {
    const unsigned char* source;  ///< the compressed bytes
    std::size_t sourceSize;
    std::size_t count, stride;  ///< of the decoded elements
    std::string mode;           ///< "ATTRIBUTES", "TRIANGLES" or "INDICES"
    std::string filter;         ///< "NONE", "OCTAHEDRAL", "QUATERNION" or "EXPONENTIAL"
};

/// Throws std::runtime_error in Volt's words for a mode, filter, count or stride the codec does
/// not take, a decoded size that the compressed bytes cannot hold, or bytes that do not decode.
std::vector<unsigned char> decodeMeshopt(const MeshoptView& view);

}  // namespace volt
