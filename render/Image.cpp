#include "render/Image.h"

#include "volume/AtomicFile.h"
#include "volume/ColorSpace.h"
#include "volume/ImageFiles.h"

namespace volt {
namespace fs = std::filesystem;

void writeImage(const Image& image, const fs::path& path) {
    const bool linear = isLinearFormat(path);
    std::vector<float> pixels(image.rgb);
    if (!linear)
        for (float& v : pixels) v = linearToSrgb(v);
    const fs::path tmp = temporaryBeside(path);
    try {
        writeImage(tmp, path, image.width, image.height, 3, pixels.data(), linear);
    } catch (...) {
        discardTemporary(tmp);
        throw;
    }
    commitTemporary(tmp, path);
}

}  // namespace volt
