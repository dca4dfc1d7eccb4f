#include "lang/Source.h"

#include <fstream>
#include <sstream>

namespace volt::lang {

std::string Source::format(Loc loc, const std::string& message) const {
    if (isInline && loc.line == 1) return name + ":" + std::to_string(loc.col) + ": " + message;
    return name + ":" + std::to_string(loc.line) + ":" + std::to_string(loc.col) + ": " + message;
}

Source loadSource(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error(path + ": cannot read the file");
    std::ostringstream text;
    text << in.rdbuf();
    return {path, text.str(), false};
}

Source inlineSource(const std::string& expression) { return {"<expr>", expression, true}; }

}  // namespace volt::lang
