#pragma once
// The interface of libvolt_gltf.so (mesh/GltfPlugin.cpp): tinygltf's parser and writer and
// Draco's decoder, which only a glTF file needs, kept out of the executables' start-up.
// GltfReader.cpp and MeshWriter.cpp load it on first use (util/Plugin.h). Both sides are built together, from these headers,
// so C++ types and exceptions cross.

#include "mesh/DracoMesh.h"

#include <tiny_gltf.h>  // Debian's libtinygltf: the implementation is in its shared library

#include <ostream>
#include <string>

namespace volt {

struct GltfPlugin {
    /// tinygltf's parse of a whole .gltf (binary false) or .glb file; the files it names are
    /// read through `files` and every image's bytes go to `images`.
    bool (*parse)(tinygltf::Model* model, std::string* err, std::string* warn, const std::string& bytes,
                  bool binary, const std::string& folder, const tinygltf::FsCallbacks& files,
                  tinygltf::LoadImageDataFunction images, void* imagesUser);
    /// volt::decodeDraco (mesh/DracoMesh.h).
    DracoMesh (*decodeDraco)(const unsigned char* bytes, std::size_t size, const DracoIds& ids);
    /// tinygltf's writer: the model as .glb (binary) or .gltf with its buffers embedded.
    bool (*write)(const tinygltf::Model* model, std::ostream* out, bool binary);
};

/// The plugin's functions, loaded on first use (mesh/GltfReader.cpp).
const GltfPlugin& gltfPlugin();

}  // namespace volt

extern "C" const volt::GltfPlugin* volt_gltf_plugin();
