#pragma once
// PNG files of 8-bit pixels, written a row at a time: each row takes the filter that leaves the
// smallest sum of bytes (as stb_image_write chooses), and zlib compresses the rows as they come
// into one IDAT chunk, so that writing holds two rows and zlib's window, not a filtered copy of
// the image and a compressed one (13 MB at 1500x1500).
//
//   volt::writePng("out.png", width, height, 3, bytes);  // throws std::runtime_error "out.png: ..."

#include <filesystem>

namespace volt {

/// channels: 1 (grey), 2 (grey, alpha), 3 (RGB) or 4 (RGBA); pixels row-major from the top.
void writePng(const std::filesystem::path& file, int width, int height, int channels,
              const unsigned char* pixels);

}  // namespace volt
