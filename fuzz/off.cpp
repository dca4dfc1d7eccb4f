// OFF meshes: the bytes as a .off file, through volt::readMesh.
#include "fuzz/FuzzTarget.h"
#include "mesh/MeshReader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const auto path = volt::fuzz::writeInput("in.off", data, size);
    volt::fuzz::expectCleanFailure(path.string(), volt::fuzz::text(data, size),
                                   [&] { volt::readMesh(path); });
    return 0;
}
