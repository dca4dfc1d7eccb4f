#include "render/Image.h"

#include "util/AtomicFile.h"
#include "util/ColorSpace.h"
#include "util/ImageFiles.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>

namespace volt {
namespace fs = std::filesystem;

namespace {

// The sRGB curve tabulated and interpolated: within 2e-5 of it (a third of a 16-bit step) where
// pow costs ten times as much, and every channel of every image passes here.
float encodeSrgb(float linear) {
    constexpr int kSteps = 4096;
    static const std::array<float, kSteps + 2> table = [] {
        std::array<float, kSteps + 2> t{};
        for (int i = 0; i <= kSteps; ++i) t[i] = linearToSrgb(float(i) / kSteps);
        t[kSteps + 1] = t[kSteps];
        return t;
    }();
    const float x = (linear > 0.0f ? std::min(linear, 1.0f) : 0.0f) * kSteps;  // NaN to 0
    const int i = static_cast<int>(x);
    return table[i] + (x - float(i)) * (table[i + 1] - table[i]);
}

}  // namespace

unsigned char srgbByte(float linear) { return toByte(encodeSrgb(linear)); }

std::vector<unsigned char> srgbBytes(const Image& image) {
    // Encoded and rounded straight to bytes (a float copy took 12 bytes a pixel).
    std::vector<unsigned char> bytes(image.rgb.size());
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, bytes.size(), 4096), [&](const auto& r) {
        for (std::size_t i = r.begin(); i != r.end(); ++i) bytes[i] = srgbByte(image.rgb[i]);
    });
    return bytes;
}

void writeImage(const Image& image, const fs::path& path) {
    const bool linear = isLinearFormat(path);
    const std::vector<unsigned char> bytes = linear ? std::vector<unsigned char>() : srgbBytes(image);
    const fs::path tmp = temporaryBeside(path);
    try {
        if (linear)
            writeImage(tmp, path, image.width, image.height, 3, image.rgb.data(), /*half=*/true);
        else
            writeImageBytes(tmp, path, image.width, image.height, 3, bytes.data());
    } catch (...) {
        discardTemporary(tmp);
        throw;
    }
    commitTemporary(tmp, path);
}

}  // namespace volt
