#include "volume/ScanImport.h"

namespace volt {
namespace fs = std::filesystem;

std::string scanFormat(const fs::path& path) {
    fs::path p = path;
    std::string ext = p.extension().string();
    if (ext == ".gz") ext = p.replace_extension().extension().string();
    for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return ext;
}

ScanArray readRaw(const fs::path& path, const RawLayout& layout) {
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

Volume importScan(const fs::path& input, const ImportOptions& options) {
    const std::string format = scanFormat(input);
    ScanArray scan;
    std::error_code ec;
    if (options.raw)
        scan = readRaw(input, *options.raw);
    else if (format == ".tif" || format == ".tiff" || fs::is_directory(input, ec))
        scan = readTiffStack(input, options.spacing);
    else if (format == ".nii" || format == ".hdr")
        scan = readNifti(input, options.frame);
    else if (format == ".inr")
        scan = readInr(input);
    else if (format == ".slc")
        scan = readSlc(input);
    else if (format == ".raw" || format == ".bin" || format == ".dat")
        scanError(input,
                  "a raw array needs its layout: --dims X,Y,Z and --type (and --spacing, --big-endian, "
                  "--header-bytes)");
    else
        scanError(input, "unknown scan format '" + format +
                             "' (NIfTI .nii/.nii.gz/.hdr, Inrimage .inr, VolVis .slc, TIFF .tif or a folder "
                             "of them, or raw with --dims)");
    Volume v = toVolume(scan, options.values, input);
    v.extra["source"] = input.filename().string();
    return v;
}

}  // namespace volt
