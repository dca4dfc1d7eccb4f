#include "volume/AtomicFile.h"

#include <random>
#include <stdexcept>
#include <string>

namespace volt {
namespace fs = std::filesystem;

void checkDestination(const fs::path& path) {
    const fs::path dir = path.has_parent_path() ? path.parent_path() : fs::path(".");
    std::error_code ec;
    if (!fs::is_directory(dir, ec))
        throw std::runtime_error(path.string() + ": directory '" + dir.string() + "' does not exist");
    if (fs::is_directory(path, ec)) throw std::runtime_error(path.string() + ": is a directory");
}

fs::path temporaryBeside(const fs::path& path) {
    checkDestination(path);
    const fs::path dir = path.has_parent_path() ? path.parent_path() : fs::path(".");
    std::string name = ".";
    name += path.filename().string();
    name += '.';
    name += std::to_string(std::random_device{}());
    name += ".tmp";
    return dir / name;
}

void commitTemporary(const fs::path& tmp, const fs::path& path) {
    std::error_code ec;
    fs::rename(tmp, path, ec);
    if (ec) {
        discardTemporary(tmp);
        throw std::runtime_error(path.string() + ": cannot write (" + ec.message() + ")");
    }
}

void discardTemporary(const fs::path& tmp) noexcept {
    std::error_code ec;
    fs::remove(tmp, ec);
}

}  // namespace volt
