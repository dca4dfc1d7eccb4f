#include "util/WholeFile.h"

#include "util/InputChecks.h"

#include <fstream>

namespace volt {

std::string readWholeFile(const std::filesystem::path& path, TextCursor::Raise raise) {
    std::error_code ec;
    const auto size = std::filesystem::file_size(path, ec);
    if (ec || !std::filesystem::is_regular_file(path, ec)) raise(path.string() + ": cannot be read as a file");
    if (const std::string why = tooMuchMemory(2.0 * double(size)); !why.empty())
        raise(path.string() + ": reading it " + why);
    std::ifstream in(path, std::ios::binary);
    std::string bytes(size, '\0');
    if (!in.read(bytes.data(), std::streamsize(size))) raise(path.string() + ": cannot be read");
    return bytes;
}

}  // namespace volt
