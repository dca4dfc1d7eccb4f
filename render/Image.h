#pragma once
// A rendered image: linear RGB and coverage, written through OpenImageIO.
//
//   volt::writeImage(image, "out.png");  // 8-bit formats get the sRGB curve, EXR/HDR stay linear

#include "util/HugePages.h"

#include <filesystem>
#include <vector>

namespace volt {

struct Image {
    int width = 0, height = 0;
    using Floats = std::vector<float, HugePageAllocator<float>>;
    Floats rgb;    ///< linear, row-major from the top-left, 3 floats a pixel
    Floats alpha;  ///< fraction of a pixel's samples that hit an object

    Image(int w, int h)
        : width(w), height(h), rgb(std::size_t(w) * h * 3), alpha(std::size_t(w) * h) {}  // zeros (util/HugePages.h)
    float* pixel(int x, int y) { return &rgb[(std::size_t(y) * width + x) * 3]; }
    const float* pixel(int x, int y) const { return &rgb[(std::size_t(y) * width + x) * 3]; }
};

/// One linear channel as an 8-bit sRGB value, as 8-bit files store it.
unsigned char srgbByte(float linear);
/// The image as 8-bit sRGB, 3 bytes a pixel (for 8-bit files and videos).
std::vector<unsigned char> srgbBytes(const Image& image);

/// Writes RGB to a temporary file beside `path` and renames it into place; the format follows
/// the extension. Throws std::runtime_error "path: reason".
void writeImage(const Image& image, const std::filesystem::path& path);

}  // namespace volt
