#include "mesh/MeshoptViews.h"

#include "util/InputChecks.h"

#include <meshoptimizer.h>

namespace volt {

namespace {

[[noreturn]] void fail(const std::string& what) { throw std::runtime_error(what); }

}  // namespace

std::vector<unsigned char> decodeMeshopt(const MeshoptView& v) {
    // The codec asserts on these (aborting the process): they are checked here first.
    const bool attributes = v.mode == "ATTRIBUTES", triangles = v.mode == "TRIANGLES",
               indices = v.mode == "INDICES";
    if (!attributes && !triangles && !indices)
        fail("EXT_meshopt_compression mode " + printable(v.mode) +
             " is not one of ATTRIBUTES, TRIANGLES, INDICES");
    if (attributes && (v.stride == 0 || v.stride > 256 || v.stride % 4 != 0))
        fail("EXT_meshopt_compression attributes of " + std::to_string(v.stride) +
             " bytes (the codec takes 4 to 256, a multiple of 4)");
    if (!attributes && v.stride != 2 && v.stride != 4)
        fail("EXT_meshopt_compression indices of " + std::to_string(v.stride) + " bytes (2 or 4)");
    if (triangles && v.count % 3 != 0)
        fail("EXT_meshopt_compression triangles of " + std::to_string(v.count) +
             " indices, not a multiple of 3");
    const bool octahedral = v.filter == "OCTAHEDRAL", quaternion = v.filter == "QUATERNION",
               exponential = v.filter == "EXPONENTIAL";
    if (!octahedral && !quaternion && !exponential && v.filter != "NONE")
        fail("EXT_meshopt_compression filter " + printable(v.filter) +
             " is not one of NONE, OCTAHEDRAL, QUATERNION, EXPONENTIAL");
    if ((octahedral || quaternion || exponential) && !attributes)
        fail("EXT_meshopt_compression filters apply to attributes only");
    if ((octahedral && v.stride != 4 && v.stride != 8) || (quaternion && v.stride != 8))
        fail("EXT_meshopt_compression filter " + v.filter + " on " + std::to_string(v.stride) +
             "-byte elements");
    // The codecs spend at least 2 bits on 16 vertex bytes and a byte on a triangle or index:
    // a larger decoded size is a lie of the file's, refused before allocating.
    const double bytes = double(v.count) * double(v.stride);
    const double most = attributes ? 64.0 * double(v.sourceSize) + 4096.0
                                   : double(v.sourceSize) * double(v.stride) * 3.0 + 4096.0;
    if (bytes > most)
        fail("EXT_meshopt_compression view says " + std::to_string(v.count) + " elements of " +
             std::to_string(v.stride) + " bytes, more than its " + std::to_string(v.sourceSize) +
             " compressed bytes can hold");
    if (const std::string why = tooMuchMemory(bytes); !why.empty())
        fail("an EXT_meshopt_compression view " + why);
    std::vector<unsigned char> out(static_cast<std::size_t>(bytes));
    int status;
    if (attributes)
        status = meshopt_decodeVertexBuffer(out.data(), v.count, v.stride, v.source, v.sourceSize);
    else if (triangles)
        status = meshopt_decodeIndexBuffer(out.data(), v.count, v.stride, v.source, v.sourceSize);
    else
        status = meshopt_decodeIndexSequence(out.data(), v.count, v.stride, v.source, v.sourceSize);
    // meshoptimizer's statuses: -2 the data ends early or is not its format, -3 the data is
    // corrupt, -1 an unknown version.
    if (status != 0)
        fail(std::string("EXT_meshopt_compression data does not decode (") +
             (status == -1 ? "an encoding version meshoptimizer does not know" : status == -2 ? "it ends early" : "it is corrupt") +
             ")");
    if (octahedral) meshopt_decodeFilterOct(out.data(), v.count, v.stride);
    if (quaternion) meshopt_decodeFilterQuat(out.data(), v.count, v.stride);
    if (exponential) meshopt_decodeFilterExp(out.data(), v.count, v.stride);
    return out;
}

}  // namespace volt
