// glTF: the bytes as a .glb when they start with its magic, else as a .gltf, through
// volt::readMesh (external buffers and images are looked for in the scratch folder).
#include "fuzz/FuzzTarget.h"
#include "mesh/MeshReader.h"

#include <cstring>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const bool binary = size >= 4 && std::memcmp(data, "glTF", 4) == 0;
    const auto path = volt::fuzz::writeInput(binary ? "in.glb" : "in.gltf", data, size);
    volt::fuzz::expectCleanFailure(path.string(), volt::fuzz::text(data, size),
                                   [&] { volt::readMesh(path); });
    return 0;
}
