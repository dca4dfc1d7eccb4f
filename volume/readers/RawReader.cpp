// Headerless raw arrays: the layout (sizes, sample type, byte order, spacing, bytes to skip)
// comes from the command line (--dims, --type, ...), not from the file.

#include "volume/ScanImport.h"

namespace volt {
namespace fs = std::filesystem;

ScanArray readRaw(const fs::path& path, const ImportOptions& options) {
    const RawLayout& layout = *options.raw;
    std::vector<unsigned char> bytes = readFileBytes(path);
    if (bytes.size() < layout.headerBytes)
        scanError(path, "shorter (" + std::to_string(bytes.size()) + " bytes) than its " +
                            std::to_string(layout.headerBytes) + "-byte header");
    ScanArray scan;
    scan.dims = layout.dims;
    scan.type = layout.type;
    scan.bigEndian = layout.bigEndian;
    scan.worldFromIndex = spacingTransform(layout.spacing);
    bytes.erase(bytes.begin(), bytes.begin() + std::ptrdiff_t(layout.headerBytes));
    scan.bytes = std::move(bytes);
    return scan;
}

}  // namespace volt
