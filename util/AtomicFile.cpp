#include "util/AtomicFile.h"

#include <random>
#include <stdexcept>
#include <string>

namespace volt {
namespace fs = std::filesystem;

namespace {

// The file a write to `path` replaces: `path` itself, or what its symbolic links lead to.
fs::path target(const fs::path& path) {
    std::error_code ec;
    const fs::file_status link = fs::symlink_status(path, ec);
    if (!fs::exists(link)) return path;
    const fs::file_status st = fs::status(path, ec);
    if (fs::is_symlink(link) && !fs::exists(st))
        throw std::runtime_error(path.string() + ": is a symbolic link to a missing file");
    if (fs::is_directory(st)) throw std::runtime_error(path.string() + ": is a directory");
    if (!fs::is_regular_file(st))
        throw std::runtime_error(
            path.string() + ": is not a regular file (a device, FIFO or socket); Volt writes only to files");
    return fs::is_symlink(link) ? fs::canonical(path, ec) : path;
}

// The folder `path`'s target lies in, which must exist.
fs::path folderOf(const fs::path& path, const fs::path& file) {
    const fs::path dir = file.has_parent_path() ? file.parent_path() : fs::path(".");
    std::error_code ec;
    if (!fs::is_directory(dir, ec))
        throw std::runtime_error(path.string() + ": directory '" + dir.string() + "' does not exist");
    return dir;
}

}  // namespace

void checkDestination(const fs::path& path) { folderOf(path, target(path)); }

fs::path temporaryBeside(const fs::path& path) {
    const fs::path file = target(path);
    const fs::path dir = folderOf(path, file);
    std::string name = ".";
    name += file.filename().string();
    name += '.';
    name += std::to_string(std::random_device{}());
    name += ".tmp";
    return dir / name;
}

void commitTemporary(const fs::path& tmp, const fs::path& path) {
    std::error_code ec;
    fs::path file;
    try {
        file = target(path);  // again: the destination may have changed during the work
    } catch (...) {
        discardTemporary(tmp);
        throw;
    }
    fs::rename(tmp, file, ec);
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
