// OBJ with its MTL: the bytes up to a line "#MTL" as in.obj, the rest as in.mtl (which the OBJ
// may name with "mtllib in.mtl"), through volt::readMesh.
#include "fuzz/FuzzTarget.h"
#include "mesh/MeshReader.h"

#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view all(reinterpret_cast<const char*>(data), size);
    const std::size_t split = all.find("\n#MTL\n");
    volt::fuzz::writeInput("in.mtl", split == all.npos ? std::string_view() : all.substr(split + 6));
    const auto path = volt::fuzz::writeInput("in.obj", all.substr(0, split));
    volt::fuzz::expectCleanFailure(path.parent_path().string(), volt::fuzz::text(data, size),
                                   [&] { volt::readMesh(path); });
    return 0;
}
