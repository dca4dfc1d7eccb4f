#include "util/ImageFiles.h"

#include "util/WholeFile.h"

#include "util/InputChecks.h"
#include "util/MemoryBudget.h"
#include "util/OiioPlugin.h"
#include "util/Plugin.h"
#include "util/PngWriter.h"
#include "util/QuietStderr.h"
#include "util/ScalarType.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <vector>

namespace volt {
namespace fs = std::filesystem;

namespace {

struct Plugin {
    decltype(&volt_oiio_read) read = nullptr;
    decltype(&volt_oiio_free) free = nullptr;
    decltype(&volt_oiio_is_linear) isLinear = nullptr;
    decltype(&volt_oiio_write) write = nullptr;
    decltype(&volt_oiio_read_pages) readPages = nullptr;
    decltype(&volt_oiio_free_bytes) freeBytes = nullptr;
};

const Plugin& plugin() {
    static const Plugin p = [] {
        const char* file = "libvolt_oiio.so";
        void* lib = loadPlugin(file, "the image plugin");
        auto get = [&](auto& f, const char* name) { pluginFunction(f, lib, file, name); };
        Plugin q;
        get(q.read, "volt_oiio_read"), get(q.free, "volt_oiio_free"), get(q.isLinear, "volt_oiio_is_linear");
        get(q.write, "volt_oiio_write"), get(q.readPages, "volt_oiio_read_pages"),
            get(q.freeBytes, "volt_oiio_free_bytes");
        return q;
    }();
    return p;
}

void requireRegularFile(const fs::path& path) {
    std::error_code ec;
    if (const std::string why = notAFile(path); !why.empty()) throw std::runtime_error(path.string() + ": " + why);
}

// A decoder's error in Volt's words: OpenImageIO passes libpng's on with the library's name
// ("PNG read error: IDAT: invalid window size (libpng); PNG library error").
std::string decoderWords(std::string e) {
    for (const char* noise : {" (libpng)", "PNG library error"})
        for (std::size_t at; (at = e.find(noise)) != std::string::npos;) e.erase(at, std::strlen(noise));
    while (!e.empty() && (std::isspace(static_cast<unsigned char>(e.back())) || e.back() == ';'))
        e.pop_back();
    if (e.starts_with("PNG read error: ")) e = "corrupt PNG data: " + e.substr(16);
    return plain(e);
}

DecodedImage read(const std::string& name, const unsigned char* bytes, std::size_t size) {
    const Plugin& p = plugin();
    DecodedImage img;
    int integer = 0;
    float* pixels = nullptr;
    char err[512];
    const QuietStderr quiet;
    if (p.read(name.c_str(), bytes, size, defaultMemoryLimit() / 2, &img.width, &img.height, &img.channels,
               &integer, &pixels, err, sizeof err))
        throw std::runtime_error(name + ": cannot read the image (" + decoderWords(err) + ")");
    img.integer = integer != 0;
    img.pixels.assign(pixels, pixels + std::size_t(img.width) * img.height * img.channels);
    p.free(pixels);
    return img;
}

}  // namespace

DecodedImage readImage(const fs::path& path) {
    requireRegularFile(path);
    return read(path.string(), nullptr, 0);
}

DecodedPages readImagePages(const fs::path& path) {
    requireRegularFile(path);
    const Plugin& p = plugin();
    DecodedPages pages;
    unsigned char* bytes = nullptr;
    char err[512];
    const QuietStderr quiet;
    if (p.readPages(path.c_str(), defaultMemoryLimit() / 2, &pages.width, &pages.height, &pages.depth,
                    &pages.type, &bytes, pages.spacing, err, sizeof err))
        throw std::runtime_error(path.string() + ": cannot read the image (" + decoderWords(err) + ")");
    pages.bytes.assign(bytes, bytes + std::size_t(pages.width) * pages.height * pages.depth *
                                          sizeOf(static_cast<ScalarType>(pages.type)));
    p.freeBytes(bytes);
    return pages;
}

DecodedImage readImage(const unsigned char* bytes, std::size_t size, const std::string& nameForFormat) {
    return read(nameForFormat, bytes, size);
}

// PNG, the common case, is written without loading OpenImageIO (which takes a few tenths of a
// second to load with its dependencies).
bool isPng(const fs::path& name) {
    std::string ext = name.extension().string();
    for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return ext == ".png";
}

bool isLinearFormat(const fs::path& name) {
    if (isPng(name)) return false;
    int linear = 0;
    char err[512];
    if (plugin().isLinear(name.c_str(), &linear, err, sizeof err))
        throw std::runtime_error(name.string() + ": " + err);
    return linear != 0;
}

void writeImage(const fs::path& file, const fs::path& nameForFormat, int width, int height, int channels,
                const float* pixels, bool half) {
    if (!half) {
        std::vector<unsigned char> bytes(std::size_t(width) * height * channels);
        for (std::size_t i = 0; i < bytes.size(); ++i) bytes[i] = toByte(pixels[i]);
        writeImageBytes(file, nameForFormat, width, height, channels, bytes.data());
        return;
    }
    char err[512];
    if (plugin().write(file.c_str(), nameForFormat.c_str(), width, height, channels, pixels, 1, err,
                       sizeof err))
        throw std::runtime_error(nameForFormat.string() + ": cannot write image (" + err + ")");
}

void writeImageBytes(const fs::path& file, const fs::path& nameForFormat, int width, int height, int channels,
                     const unsigned char* bytes) {
    if (isPng(nameForFormat)) {
        try {
            writePng(file, width, height, channels, bytes);
        } catch (const std::runtime_error&) {
            throw std::runtime_error(nameForFormat.string() + ": cannot write image");
        }
        return;
    }
    char err[512];
    if (plugin().write(file.c_str(), nameForFormat.c_str(), width, height, channels, bytes, 0, err,
                       sizeof err))
        throw std::runtime_error(nameForFormat.string() + ": cannot write image (" + err + ")");
}

}  // namespace volt
