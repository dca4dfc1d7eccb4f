#include "util/WholeFile.h"

#include "util/InputChecks.h"

#include <fstream>

namespace volt {

std::string notAFile(const std::filesystem::path& path) {
    std::error_code ec;
    const auto status = std::filesystem::status(path, ec);
    if (!std::filesystem::exists(status)) return "no such file";
    if (std::filesystem::is_directory(status)) return "is a directory";
    if (!std::filesystem::is_regular_file(status)) return "is not a regular file (a FIFO, device or socket)";
    return "";
}

std::string readWholeFile(const std::filesystem::path& path, TextCursor::Raise raise) {
    if (const std::string why = notAFile(path); !why.empty()) raise(path.string() + ": " + why);
    std::error_code ec;
    const auto size = std::filesystem::file_size(path, ec);
    if (ec) raise(path.string() + ": cannot be read");
    if (const std::string why = tooMuchMemory(2.0 * double(size)); !why.empty())
        raise(path.string() + ": reading it " + why);
    std::ifstream in(path, std::ios::binary);
    std::string bytes(size, '\0');
    if (!in.read(bytes.data(), std::streamsize(size))) raise(path.string() + ": cannot be read");
    return bytes;
}

}  // namespace volt
