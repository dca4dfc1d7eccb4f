#include "render/Image.h"

#include "volume/AtomicFile.h"
#include "volume/ColorSpace.h"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace volt {
namespace fs = std::filesystem;

void writeImage(const Image& image, const fs::path& path) {
    const std::string name = path.string();
    auto out = OIIO::ImageOutput::create(name);
    if (!out) throw std::runtime_error(name + ": no image format for this extension (" + OIIO::geterror() + ")");
    const std::string format = out->format_name();
    const bool linear = format == "openexr" || format == "hdr";

    OIIO::ImageSpec spec(image.width, image.height, 3, linear ? OIIO::TypeDesc::HALF : OIIO::TypeDesc::UINT8);
    spec.attribute("oiio:ColorSpace", linear ? "Linear" : "sRGB");
    std::vector<float> pixels(image.rgb);
    if (!linear)
        for (float& v : pixels) v = linearToSrgb(v);

    const fs::path tmp = temporaryBeside(path);
    if (!out->open(tmp.string(), spec) || !out->write_image(OIIO::TypeDesc::FLOAT, pixels.data()) || !out->close()) {
        const std::string why = out->geterror();
        discardTemporary(tmp);
        throw std::runtime_error(name + ": cannot write image (" + why + ")");
    }
    commitTemporary(tmp, path);
}

}  // namespace volt
