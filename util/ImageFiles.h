#pragma once
// Reading and writing images through OpenImageIO, loaded only when an image is read or written:
// OpenImageIO's dependencies (OpenCV, FFmpeg, DCMTK, ...) take about 0.3 s to load, longer than
// most commands take. It lives in the plugin libvolt_oiio.so beside the executable.
//
//   volt::DecodedImage img = volt::readImage("albedo.png");
//   if (volt::isLinearFormat("out.exr")) ...
//   volt::writeImage(tmp, "out.png", width, height, 3, pixels, /*half=*/false);

#include <algorithm>
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace volt {

struct DecodedImage {
    int width = 0, height = 0, channels = 0;
    bool integer = false;       ///< stored as 8- or 16-bit integers (so sRGB-encoded)
    std::vector<float> pixels;  ///< row-major from the top, `channels` floats a pixel, in [0, 1] for integers
};

/// Throws std::runtime_error "path: reason".
DecodedImage readImage(const std::filesystem::path& path);
/// An image held in memory; `nameForFormat`'s extension tells the format.
DecodedImage readImage(const unsigned char* bytes, std::size_t size, const std::string& nameForFormat);

/// Every page of a multi-page image (a TIFF stack), first channel, as stored.
struct DecodedPages {
    int width = 0, height = 0, depth = 0;
    int type = 0;                      ///< a volt::ScalarType
    std::vector<unsigned char> bytes;  ///< width * height * depth samples, x fastest, page by page
    double spacing[3] = {0, 0, 0};     ///< from the resolution tags and ImageJ's description; 0 if absent
};
/// Throws std::runtime_error "path: reason".
DecodedPages readImagePages(const std::filesystem::path& path);

/// Whether files named like this store linear floats (EXR, HDR) rather than sRGB integers.
/// Throws std::runtime_error when no format has this extension.
bool isLinearFormat(const std::filesystem::path& name);

/// Writes pixels to `file` in the format `nameForFormat`'s extension names, as 16-bit floats
/// when `half`, else as 8-bit integers (toByte). Throws std::runtime_error "nameForFormat: reason".
void writeImage(const std::filesystem::path& file, const std::filesystem::path& nameForFormat, int width,
                int height, int channels, const float* pixels, bool half);
/// The same for pixels that are already 8-bit integers.
void writeImageBytes(const std::filesystem::path& file, const std::filesystem::path& nameForFormat, int width,
                     int height, int channels, const unsigned char* bytes);
/// A value in [0, 1] as an 8-bit integer, rounded to nearest (what OpenImageIO's conversion gives).
inline unsigned char toByte(float v) {
    return static_cast<unsigned char>((v > 0.0f ? std::min(v, 1.0f) : 0.0f) * 255.0f + 0.5f);
}

}  // namespace volt
