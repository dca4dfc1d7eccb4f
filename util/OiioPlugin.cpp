// libvolt_oiio.so: OpenImageIO behind a C interface, so that Volt loads it only when needed.
#include "util/OiioPlugin.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include "util/ScalarType.h"

#include <sys/stat.h>

#include <cstring>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace {

int failWith(const std::string& message, char* err, std::size_t errSize) {
    if (errSize > 0) {
        std::strncpy(err, message.c_str(), errSize - 1);
        err[errSize - 1] = '\0';
    }
    return 1;
}

constexpr const char* kPictureFormats[] = {"png", "jpeg",  "tiff", "openexr", "hdr",
                                           "bmp", "targa", "pnm",  "webp",    "gif"};

// The reader of the format `name`'s extension names, opened; OpenImageIO's own open() would try
// every format it knows on a file that is not what its name says, OpenVDB's among them.
std::unique_ptr<OIIO::ImageInput> openPicture(const char* name, const OIIO::ImageSpec* config,
                                              std::string& error) {
    auto in = OIIO::ImageInput::create(name, false, config);
    if (!in) {
        error = "not an image format Volt reads (PNG, JPEG, TIFF, EXR, HDR, BMP, TGA, PNM, WebP or GIF)";
        OIIO::geterror();  // cleared
        return nullptr;
    }
    bool picture = false;
    for (const char* f : kPictureFormats) picture |= in->format_name() == std::string(f);
    if (!picture) {
        error = std::string("the ") + in->format_name() + " format is not a picture format Volt reads";
        return nullptr;
    }
    OIIO::ImageSpec spec;
    if (!(config ? in->open(name, spec, *config) : in->open(name, spec))) {
        error = in->geterror();
        if (error.empty()) error = "not a valid " + std::string(in->format_name()) + " file";
        return nullptr;
    }
    return in;
}

// Empty when width x height x channels of `bytesPerSample` fit `maxBytes`, and what the file
// declares could come from its `sourceBytes`: no compression a picture format uses inflates by
// more than deflate's 1032 to 1, times 8 for one-bit samples.
std::string tooLarge(const OIIO::ImageSpec& spec, double bytesPerSample, double maxBytes,
                     double sourceBytes) {
    if (spec.width < 1 || spec.height < 1 || spec.nchannels < 1 || spec.depth > 1)
        return "the image has no pixels, or is a volume";
    const double samples = double(spec.width) * spec.height * spec.nchannels;
    const std::string size = std::to_string(spec.width) + "x" + std::to_string(spec.height);
    if (samples > sourceBytes * 1032 * 8 + (1 << 20))
        return "it declares " + size + " pixels, more than its " +
               std::to_string(static_cast<long long>(sourceBytes)) + " bytes can hold";
    if (samples * bytesPerSample <= maxBytes) return {};
    return "a " + size + " image of " + std::to_string(spec.nchannels) + " channels needs " +
           std::to_string(static_cast<long long>(samples * bytesPerSample / (1 << 20))) +
           " MiB, more than this machine allows";
}

double fileBytes(const char* name) {
    struct stat st {};
    return ::stat(name, &st) == 0 ? double(st.st_size) : 0.0;
}

// OpenImageIO's "could not find a format writer for ..." in Volt's words.
std::string noFormat(const char* name) {
    const std::string ext = std::filesystem::path(name).extension().string();
    return ext.empty() ? "no image format: the name has no extension (write .png, .jpg, .tif or .exr)"
                       : "no image format is written as '" + ext + "' (write .png, .jpg, .tif or .exr)";
}

}  // namespace

extern "C" {

int volt_oiio_read(const char* name, const unsigned char* bytes, std::size_t size, double maxBytes,
                   int* width, int* height, int* channels, int* integer, float** pixels, char* err,
                   std::size_t errSize) {
    // OpenImageIO 2.4 takes a memory reader through this configuration hint.
    OIIO::Filesystem::IOMemReader memory(const_cast<unsigned char*>(bytes), bytes ? size : 0);
    OIIO::ImageSpec config;
    void* proxy = &memory;
    if (bytes) config.attribute("oiio:ioproxy", OIIO::TypeDesc::PTR, &proxy);
    std::string error;
    auto in = openPicture(name, bytes ? &config : nullptr, error);
    if (!in) return failWith(error, err, errSize);
    const OIIO::ImageSpec& spec = in->spec();
    if (const std::string why =
            tooLarge(spec, sizeof(float), maxBytes, bytes ? double(size) : fileBytes(name));
        !why.empty())
        return failWith(why, err, errSize);
    const std::size_t n = std::size_t(spec.width) * spec.height * spec.nchannels;
    float* data = new float[n];
    if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, data)) {
        delete[] data;
        return failWith(in->geterror(), err, errSize);
    }
    *width = spec.width, *height = spec.height, *channels = spec.nchannels;
    *integer =
        spec.format.basetype == OIIO::TypeDesc::UINT8 || spec.format.basetype == OIIO::TypeDesc::UINT16;
    *pixels = data;
    return 0;
}

void volt_oiio_free(float* pixels) { delete[] pixels; }

int volt_oiio_read_pages(const char* name, double maxBytes, int* width, int* height, int* depth, int* type,
                         unsigned char** bytes, double spacing[3], char* err, std::size_t errSize) {
    std::string error;
    auto in = openPicture(name, nullptr, error);
    if (!in) return failWith(error, err, errSize);
    const OIIO::ImageSpec first = in->spec();
    const double source = fileBytes(name);
    if (const std::string why = tooLarge(first, 1.0, maxBytes, source); !why.empty())
        return failWith(why, err, errSize);
    using volt::ScalarType;
    ScalarType t;
    switch (first.format.basetype) {
    case OIIO::TypeDesc::UINT8: t = ScalarType::UInt8; break;
    case OIIO::TypeDesc::INT8: t = ScalarType::Int8; break;
    case OIIO::TypeDesc::UINT16: t = ScalarType::UInt16; break;
    case OIIO::TypeDesc::INT16: t = ScalarType::Int16; break;
    case OIIO::TypeDesc::UINT32: t = ScalarType::UInt32; break;
    case OIIO::TypeDesc::INT32: t = ScalarType::Int32; break;
    case OIIO::TypeDesc::HALF:
    case OIIO::TypeDesc::FLOAT: t = ScalarType::Float32; break;
    case OIIO::TypeDesc::DOUBLE: t = ScalarType::Float64; break;
    default:
        return failWith(
            std::string("pixel type ") + first.format.c_str() + " is not a scalar type Volt imports", err,
            errSize);
    }
    const OIIO::TypeDesc asStored = t == ScalarType::Float32 ? OIIO::TypeDesc::FLOAT : first.format;
    const std::size_t page = std::size_t(first.width) * first.height * asStored.size();
    std::vector<unsigned char> data;
    for (int sub = 0; in->seek_subimage(sub, 0); ++sub) {
        const OIIO::ImageSpec& spec = in->spec();
        if (spec.width != first.width || spec.height != first.height || spec.format != first.format)
            return failWith("page " + std::to_string(sub) + " differs in size or type from the first", err,
                            errSize);
        if (double(data.size() + page) * 2 > maxBytes)
            return failWith("the pages need more memory than this machine allows", err, errSize);
        if (double(data.size() + page) > source * 1032 * 8 + (1 << 20))
            return failWith(
                "its " + std::to_string(sub + 1) + " pages declare more pixels than its bytes can hold", err,
                errSize);
        data.resize(data.size() + page);
        if (!in->read_image(sub, 0, 0, 1, asStored, data.data() + data.size() - page))
            return failWith(in->geterror(), err, errSize);
    }
    const float xres = first.get_float_attribute("XResolution", 0.0f),
                yres = first.get_float_attribute("YResolution", 0.0f);
    spacing[0] = xres > 0.0f ? 1.0 / xres : 0.0;
    spacing[1] = yres > 0.0f ? 1.0 / yres : 0.0;
    spacing[2] = 0.0;
    const std::string description = first.get_string_attribute("ImageDescription");
    if (const auto at = description.find("spacing="); at != std::string::npos)
        spacing[2] = std::atof(description.c_str() + at + 8);
    *width = first.width, *height = first.height, *depth = int(data.size() / page), *type = int(t);
    *bytes = new unsigned char[data.size()];
    std::memcpy(*bytes, data.data(), data.size());
    return 0;
}

void volt_oiio_free_bytes(unsigned char* bytes) { delete[] bytes; }

int volt_oiio_is_linear(const char* name, int* linear, char* err, std::size_t errSize) {
    auto out = OIIO::ImageOutput::create(name);
    if (!out) return failWith(noFormat(name), err, errSize);
    const std::string format = out->format_name();
    *linear = format == "openexr" || format == "hdr";
    return 0;
}

int volt_oiio_write(const char* file, const char* nameForFormat, int width, int height, int channels,
                    const void* pixels, int half, char* err, std::size_t errSize) {
    auto out = OIIO::ImageOutput::create(nameForFormat);
    if (!out) return failWith(noFormat(nameForFormat), err, errSize);
    OIIO::ImageSpec spec(width, height, channels, half ? OIIO::TypeDesc::HALF : OIIO::TypeDesc::UINT8);
    spec.attribute("oiio:ColorSpace", half ? "Linear" : "sRGB");
    if (!out->open(file, spec) ||
        !out->write_image(half ? OIIO::TypeDesc::FLOAT : OIIO::TypeDesc::UINT8, pixels) || !out->close())
        return failWith(out->geterror(), err, errSize);
    return 0;
}

}  // extern "C"
