#pragma once
// PNG files of 8-bit pixels: each row takes the filter that leaves the smallest sum of bytes (as
// stb_image_write chooses), and the rows are filtered and compressed on all threads in chunks of
// 256 KiB joined into one zlib stream in one IDAT chunk (util/PngWriter.cpp says how), so that
// writing holds a few chunks, not a filtered copy of the image and a compressed one.
//
//   volt::writePng("out.png", width, height, 3, bytes);  // throws std::runtime_error "out.png: ..."

#include <filesystem>

namespace volt {

/// channels: 1 (grey), 2 (grey, alpha), 3 (RGB) or 4 (RGBA); pixels row-major from the top.
void writePng(const std::filesystem::path& file, int width, int height, int channels,
              const unsigned char* pixels);

}  // namespace volt
