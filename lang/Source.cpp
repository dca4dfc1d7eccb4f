#include "lang/Source.h"

#include "util/WholeFile.h"

#include <filesystem>

namespace volt::lang {

std::string Source::format(Loc loc, const std::string& message) const {
    if (isInline && loc.line == 1) return name + ":" + std::to_string(loc.col) + ": " + message;
    return name + ":" + std::to_string(loc.line) + ":" + std::to_string(loc.col) + ": " + message;
}

namespace {
[[noreturn]] void raiseSourceError(const std::string& message) { throw Error(message); }
// A model or texture is text a person writes: a larger file is not one.
constexpr std::uintmax_t kMostSourceBytes = 64u << 20;
}  // namespace

Source loadSource(const std::string& path) {
    if (const std::string why = notAFile(path); !why.empty()) throw Error(path + ": " + why);
    std::error_code ec;
    if (std::filesystem::file_size(path, ec) > kMostSourceBytes)
        throw Error(path + ": more than 64 MiB of text, too large for a model or texture source");
    Source source{path, readWholeFile(path, raiseSourceError), false};
    if (source.text.empty()) throw Error(path + ": the file is empty");
    return source;
}

Source inlineSource(const std::string& expression) { return {"<expr>", expression, true}; }

}  // namespace volt::lang
