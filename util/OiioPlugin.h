#pragma once
// The C interface of libvolt_oiio.so (util/OiioPlugin.cpp), which util/ImageFiles.cpp
// loads on first use. Every function returns 0 on success and otherwise writes a message into
// err (at most errSize bytes). Readers take only the format the name's extension says, among
// the picture formats (PNG, JPEG, TIFF, EXR, HDR, BMP, Targa, PNM, WebP, GIF), never another
// one by trying them all, and refuse an image whose pixels would take more than maxBytes.

#include <cstddef>

extern "C" {
int volt_oiio_read(const char* name, const unsigned char* bytes, std::size_t size, double maxBytes,
                   int* width, int* height, int* channels, int* integer, float** pixels, char* err,
                   std::size_t errSize);
void volt_oiio_free(float* pixels);
int volt_oiio_is_linear(const char* name, int* linear, char* err, std::size_t errSize);
/// half: pixels are linear floats, written as 16-bit floats; else sRGB bytes, written as they are.
int volt_oiio_write(const char* file, const char* nameForFormat, int width, int height, int channels,
                    const void* pixels, int half, char* err, std::size_t errSize);
/// Every page (subimage) of a multi-page image, first channel, in its stored type: `type` is a
/// volt::ScalarType as int, `bytes` width*height*depth samples (freed with volt_oiio_free_bytes),
/// spacing the pixel size from the resolution tags and ImageJ's "spacing=" (0 where absent).
int volt_oiio_read_pages(const char* name, double maxBytes, int* width, int* height, int* depth, int* type,
                         unsigned char** bytes, double spacing[3], char* err, std::size_t errSize);
void volt_oiio_free_bytes(unsigned char* bytes);
}
