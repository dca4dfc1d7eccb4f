#include "util/AtomicFile.h"

#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstring>
#include <mutex>
#include <random>
#include <stdexcept>
#include <string>

namespace volt {
namespace fs = std::filesystem;

namespace {

// The temporaries being written, for a signal handler to remove: an interrupted or terminated
// command leaves nothing beside its outputs. Fixed slots of plain characters, since a handler may
// only read memory and call unlink().
constexpr int kSlots = 64;
constexpr std::size_t kPathBytes = 4096;
char slotPaths[kSlots][kPathBytes];
std::atomic<bool> slotUsed[kSlots];
std::mutex slotsMutex;

extern "C" void removeTemporariesAndDie(int signal) {
    for (int i = 0; i < kSlots; ++i)
        if (slotUsed[i].load()) ::unlink(slotPaths[i]);
    std::signal(signal, SIG_DFL);
    std::raise(signal);
}

void remember(const fs::path& tmp) {
    static std::once_flag handlers;
    std::call_once(handlers, [] {
        for (int signal : {SIGINT, SIGTERM, SIGHUP}) {
            struct sigaction old {};
            // A handler set by someone else (a server's) stays.
            if (::sigaction(signal, nullptr, &old) == 0 && old.sa_handler == SIG_DFL)
                std::signal(signal, removeTemporariesAndDie);
        }
    });
    const std::string text = tmp.string();
    if (text.size() >= kPathBytes) return;
    const std::lock_guard<std::mutex> lock(slotsMutex);
    for (int i = 0; i < kSlots; ++i)
        if (!slotUsed[i].load()) {
            std::memcpy(slotPaths[i], text.c_str(), text.size() + 1);
            slotUsed[i].store(true);
            return;
        }
}

void forget(const fs::path& tmp) {
    const std::string text = tmp.string();
    const std::lock_guard<std::mutex> lock(slotsMutex);
    for (int i = 0; i < kSlots; ++i)
        if (slotUsed[i].load() && text == slotPaths[i]) slotUsed[i].store(false);
}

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
    // Renaming over a file needs only its folder's permission: the file's own is checked here.
    if (::access(path.c_str(), W_OK) != 0)
        throw std::runtime_error(path.string() + ": is read-only; Volt replaces only files it may write");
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
    remember(dir / name);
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
    // A replaced file keeps its mode and, where the user may set it, its group.
    struct stat old {};
    if (::stat(file.c_str(), &old) == 0) {
        ::chmod(tmp.c_str(), old.st_mode & 07777);
        [[maybe_unused]] const int kept = ::chown(tmp.c_str(), uid_t(-1), old.st_gid);  // not everyone may
    }
    fs::rename(tmp, file, ec);
    if (ec) {
        discardTemporary(tmp);
        throw std::runtime_error(path.string() + ": cannot write (" + ec.message() + ")");
    }
    forget(tmp);
}

void discardTemporary(const fs::path& tmp) noexcept {
    std::error_code ec;
    fs::remove(tmp, ec);
    try {
        forget(tmp);
    } catch (...) {
    }
}

}  // namespace volt
