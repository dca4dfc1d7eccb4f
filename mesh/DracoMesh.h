#pragma once
// Decoding the Draco-compressed primitives of glTF's KHR_draco_mesh_compression (Google's
// libdraco, Debian's libdraco-dev), compiled into the glTF plugin (mesh/GltfPlugin.h),
// through which GltfReader.cpp calls it:
//
//   volt::DracoMesh m = plugin.decodeDraco(bytes, size, {positionId, uvId, colorId});

#include <openvdb/Types.h>

#include <array>
#include <cstddef>
#include <stdexcept>
#include <vector>

namespace volt {

struct DracoMesh {
    std::vector<std::array<float, 3>> positions;
    std::vector<std::size_t> corners;    ///< three a triangle
    std::vector<openvdb::Vec2f> uvs;     ///< per point, when asked for
    std::vector<openvdb::Vec3s> colors;  ///< per point, when asked for
};

/// The attributes to decode, by the unique ids the glTF extension gives them (-1: none).
struct DracoIds {
    int position, uv = -1, color = -1;
};

/// Throws std::runtime_error with a message in Volt's words (Draco's own quoted raw) when the
/// bytes are not a Draco mesh or lack an attribute asked for; checks every value for being finite.
DracoMesh decodeDraco(const unsigned char* bytes, std::size_t size, const DracoIds& ids);

}  // namespace volt
