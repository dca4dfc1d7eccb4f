#include "mesh/GltfPlugin.h"

namespace volt {

namespace {

bool parse(tinygltf::Model* model, std::string* err, std::string* warn, const std::string& bytes, bool binary,
           const std::string& folder, const tinygltf::FsCallbacks& files,
           tinygltf::LoadImageDataFunction images, void* imagesUser) {
    tinygltf::TinyGLTF loader;
    loader.SetImageLoader(images, imagesUser);
    loader.SetFsCallbacks(files);
    const unsigned size = static_cast<unsigned>(bytes.size());
    return binary ? loader.LoadBinaryFromMemory(
                        model, err, warn, reinterpret_cast<const unsigned char*>(bytes.data()), size, folder)
                  : loader.LoadASCIIFromString(model, err, warn, bytes.data(), size, folder);
}

bool write(const tinygltf::Model* model, std::ostream* out, bool binary) {
    tinygltf::TinyGLTF writer;
    return writer.WriteGltfSceneToStream(model, *out, !binary, binary);
}

const GltfPlugin functions{parse, decodeDraco, write};

}  // namespace

}  // namespace volt

const volt::GltfPlugin* volt_gltf_plugin() { return &volt::functions; }
