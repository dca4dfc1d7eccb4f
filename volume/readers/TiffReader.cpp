// TIFF stacks through OpenImageIO: a multi-page TIFF (each page a slice), or a folder of
// single-page slices taken in name order. The first channel, in its stored type; the pixel size
// from the resolution tags and the slice spacing from ImageJ's "spacing=", unless given.

#include "util/ImageFiles.h"
#include "util/InputChecks.h"
#include "volume/ScanImport.h"

#include <algorithm>

namespace volt {
namespace fs = std::filesystem;

namespace {

DecodedPages pagesOf(const fs::path& path) {
    try {
        return readImagePages(path);
    } catch (const std::runtime_error& e) {
        throw VolumeError(e.what());
    }
}

bool isTiff(const fs::path& p) { return scanFormat(p) == ".tif" || scanFormat(p) == ".tiff"; }

}  // namespace

bool claimsTiffFolder(const fs::path& input) {
    std::error_code ec;
    if (!fs::is_directory(input, ec)) return false;
    for (const auto& e : fs::directory_iterator(input, ec))
        if (e.is_regular_file(ec) && isTiff(e.path())) return true;
    return false;
}

ScanArray readTiffStack(const fs::path& path, const ImportOptions& options) {
    const std::optional<std::array<double, 3>>& spacing = options.spacing;
    DecodedPages stack;
    std::error_code ec;
    if (fs::is_directory(path, ec)) {
        std::vector<fs::path> slices;
        for (const auto& e : fs::directory_iterator(path, ec))
            if (e.is_regular_file() && isTiff(e.path())) slices.push_back(e.path());
        if (slices.empty()) scanError(path, "a folder with no .tif or .tiff slices");
        std::sort(slices.begin(), slices.end());
        for (const fs::path& slice : slices) {
            DecodedPages s = pagesOf(slice);
            if (stack.depth == 0) {
                stack = std::move(s);
                continue;
            }
            if (s.width != stack.width || s.height != stack.height || s.type != stack.type)
                scanError(slice, "differs in size or type from " + slices.front().filename().string());
            if (const std::string why = tooMuchMemory(2.0 * double(stack.bytes.size() + s.bytes.size()));
                !why.empty())
                scanError(path, "importing its slices " + why);
            stack.bytes.insert(stack.bytes.end(), s.bytes.begin(), s.bytes.end());
            stack.depth += s.depth;
        }
    } else {
        stack = pagesOf(path);
    }
    ScanArray scan;
    scan.dims = {stack.width, stack.height, stack.depth};
    scan.type = static_cast<ScalarType>(stack.type);
    scan.bytes = std::move(stack.bytes);
    std::array<double, 3> size{1.0, 1.0, 1.0};
    for (int a = 0; a < 3; ++a)
        if (stack.spacing[a] > 0.0) size[a] = stack.spacing[a];
    scan.worldFromIndex = spacingTransform(spacing.value_or(size));
    return scan;
}

}  // namespace volt
