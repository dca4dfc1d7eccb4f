#include "api/Models.h"

#include "api/Error.h"
#include "lang/Source.h"
#include "texture/Bake.h"
#include "texture/TextureFunctions.h"

#include <filesystem>

namespace volt::api {

bool looksLikeFile(const std::string& arg, const char* extension) {
    std::error_code ec;
    // Anything that exists is a file (a FIFO or a folder is refused as one, not parsed as text).
    return std::filesystem::exists(arg, ec) || arg.ends_with(extension);
}

namespace {

lang::Source sourceOf(const std::string& arg, const char* extension) {
    return looksLikeFile(arg, extension) ? lang::loadSource(arg) : lang::inlineSource(arg);
}

}  // namespace

Model buildModel(const std::string& model, const ModelOptions& options) {
    return guarded([&] {
        Model m;
        m.volume = buildVolume(sourceOf(model, ".csg"), options.overrides, &m.warnings, options.werror);
        return m;
    });
}

Volume bakeTexture(const Volume& volume, const std::string& texture) {
    return guarded([&] { return volt::bakeTexture(volume, *parseTexture(sourceOf(texture, ".texture"))); });
}

}  // namespace volt::api
