#pragma once
// Small image files the tests write through OpenImageIO.

#include <OpenImageIO/imageio.h>

#include <filesystem>

namespace volt::test {

/// A 2x1 RGB PNG: the left texel pure red, the right pure green (sRGB bytes). Returns success.
inline bool writeRedGreenTexture(const std::filesystem::path& path) {
    const unsigned char px[6] = {255, 0, 0, 0, 255, 0};
    auto out = OIIO::ImageOutput::create(path.string());
    return out && out->open(path.string(), OIIO::ImageSpec(2, 1, 3, OIIO::TypeDesc::UINT8)) &&
           out->write_image(OIIO::TypeDesc::UINT8, px) && out->close();
}

}  // namespace volt::test
