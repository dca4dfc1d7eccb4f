// libvolt_oiio.so: OpenImageIO behind a C interface, so that Volt loads it only when needed.
#include "volume/OiioPlugin.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <cstring>
#include <string>

namespace {

int failWith(const std::string& message, char* err, std::size_t errSize) {
    if (errSize > 0) {
        std::strncpy(err, message.c_str(), errSize - 1);
        err[errSize - 1] = '\0';
    }
    return 1;
}

}  // namespace

extern "C" {

int volt_oiio_read(const char* name, const unsigned char* bytes, std::size_t size, int* width, int* height,
                   int* channels, int* integer, float** pixels, char* err, std::size_t errSize) {
    // OpenImageIO 2.4 takes a memory reader through this configuration hint.
    OIIO::Filesystem::IOMemReader memory(const_cast<unsigned char*>(bytes), bytes ? size : 0);
    OIIO::ImageSpec config;
    void* proxy = &memory;
    if (bytes) config.attribute("oiio:ioproxy", OIIO::TypeDesc::PTR, &proxy);
    auto in = OIIO::ImageInput::open(name, &config);
    if (!in) return failWith(OIIO::geterror(), err, errSize);
    const OIIO::ImageSpec& spec = in->spec();
    const std::size_t n = std::size_t(spec.width) * spec.height * spec.nchannels;
    float* data = new float[n];
    if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, data)) {
        delete[] data;
        return failWith(in->geterror(), err, errSize);
    }
    *width = spec.width, *height = spec.height, *channels = spec.nchannels;
    *integer = spec.format.basetype == OIIO::TypeDesc::UINT8 || spec.format.basetype == OIIO::TypeDesc::UINT16;
    *pixels = data;
    return 0;
}

void volt_oiio_free(float* pixels) { delete[] pixels; }

int volt_oiio_is_linear(const char* name, int* linear, char* err, std::size_t errSize) {
    auto out = OIIO::ImageOutput::create(name);
    if (!out) return failWith("no image format for this extension (" + OIIO::geterror() + ")", err, errSize);
    const std::string format = out->format_name();
    *linear = format == "openexr" || format == "hdr";
    return 0;
}

int volt_oiio_write(const char* file, const char* nameForFormat, int width, int height, int channels,
                    const float* pixels, int half, char* err, std::size_t errSize) {
    auto out = OIIO::ImageOutput::create(nameForFormat);
    if (!out) return failWith("no image format for this extension (" + OIIO::geterror() + ")", err, errSize);
    OIIO::ImageSpec spec(width, height, channels, half ? OIIO::TypeDesc::HALF : OIIO::TypeDesc::UINT8);
    spec.attribute("oiio:ColorSpace", half ? "Linear" : "sRGB");
    if (!out->open(file, spec) || !out->write_image(OIIO::TypeDesc::FLOAT, pixels) || !out->close())
        return failWith(out->geterror(), err, errSize);
    return 0;
}

}  // extern "C"
