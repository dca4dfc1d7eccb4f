// Texture images: the bytes as a .png, .jpg or .tif (by their magic), through volt::readImage
// (OpenImageIO), as image() textures and glTF/MTL maps read them.
#include "fuzz/FuzzTarget.h"
#include "util/ImageFiles.h"

#include <cstring>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const char* name = size >= 2 && data[0] == 0xff && data[1] == 0xd8 ? "in.jpg"
                       : size >= 2 && (std::memcmp(data, "II", 2) == 0 || std::memcmp(data, "MM", 2) == 0)
                           ? "in.tif"
                           : "in.png";
    const auto path = volt::fuzz::writeInput(name, data, size);
    volt::fuzz::expectCleanFailure(path.string(), volt::fuzz::text(data, size),
                                   [&] { volt::readImage(path); });
    return 0;
}
