#include "volume/ScanImport.h"

#include "volume/Affine.h"

#include <algorithm>
#include <vector>

namespace volt {
namespace fs = std::filesystem;

// Each format's reader, in its file under volume/readers/.
ScanArray readNifti(const fs::path& path, const ImportOptions& options);
ScanArray readInr(const fs::path& path, const ImportOptions& options);
ScanArray readSlc(const fs::path& path, const ImportOptions& options);
ScanArray readTiffStack(const fs::path& path, const ImportOptions& options);
ScanArray readCube(const fs::path& path, const ImportOptions& options);
ScanArray readXsf(const fs::path& path, const ImportOptions& options);
ScanArray readDicom(const fs::path& path, const ImportOptions& options);
ScanArray readRaw(const fs::path& path, const ImportOptions& options);  // chosen by options.raw
bool claimsTiffFolder(const fs::path& input);
bool claimsDicom(const fs::path& input);

// One row a format, chosen by the extension of the input (seen through .gz) or, for a folder,
// the format that reads folders.
const std::vector<ScanFormat>& scanFormats() {
    static const std::vector<ScanFormat> formats = {
        // name, in an error, extensions, gzip, folders, options, reader (in readers/), what else it claims
        {"NIfTI", "NIfTI .nii/.nii.gz/.hdr", {".nii", ".hdr"}, true, false, {"--frame"}, readNifti},
        {"Inrimage", "Inrimage .inr", {".inr"}, true, false, {}, readInr},
        {"VolVis SLC", "VolVis .slc", {".slc"}, false, false, {}, readSlc},
        {"TIFF stacks", "TIFF .tif or a folder of them", {".tif", ".tiff"}, false, true, {"--spacing"}, readTiffStack,
         claimsTiffFolder},
        {"Gaussian cube", "Gaussian cube .cube", {".cube"}, true, false, {"--select"}, readCube},
        {"XCrySDen XSF", "XCrySDen .xsf", {".xsf"}, true, false, {"--select"}, readXsf},
        {"DICOM", "DICOM .dcm, a DICOMDIR or a folder of them", {".dcm"}, false, true, {"--select"}, readDicom,
         claimsDicom},
    };
    return formats;
}

namespace {

using Reader = ScanArray (*)(const fs::path&, const ImportOptions&);

Reader scanReader(const fs::path& input) {
    std::error_code ec;
    const bool folder = fs::is_directory(input, ec);
    const std::string format = scanFormat(input);
    for (const ScanFormat& f : scanFormats())
        if (!folder && std::find(f.extensions.begin(), f.extensions.end(), format) != f.extensions.end())
            return f.read;
    for (const ScanFormat& f : scanFormats())
        if (f.claims && f.claims(input)) return f.read;
    if (format == ".raw" || format == ".bin" || format == ".dat")
        scanError(input,
                  "a raw array needs its layout: --dims X,Y,Z and --type (and --spacing, --big-endian, "
                  "--header-bytes)");
    std::string known;
    for (const ScanFormat& f : scanFormats()) known += std::string(f.described) + ", ";
    scanError(input, "unknown scan format '" + format + "' (" + known + "or raw with --dims)");
}

}  // namespace

std::string scanFormat(const fs::path& path) {
    fs::path p = path;
    std::string ext = p.extension().string();
    if (ext == ".gz") ext = p.replace_extension().extension().string();
    for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return ext;
}

Volume importScan(const fs::path& input, const ImportOptions& options) {
    const ScanArray scan = options.raw ? readRaw(input, options) : scanReader(input)(input, options);
    Volume v = toVolume(scan, options.values, input);
    v.extra["source"] = input.filename().string();
    if (options.up != 'y') {
        // z up: -90 degrees about x takes +z to +y (and +y, a scan's front, to -z); x up: +90
        // about z takes +x to +y.
        const Affine turn = Affine::rotation(options.up == 'z' ? openvdb::Vec3d(-90, 0, 0) : openvdb::Vec3d(0, 0, 90));
        v.setTransform(openvdb::math::Transform::createLinearTransform(
            (turn * Affine::fromTransform(v.transform())).toMat4()));
        v.extra["volt:up"] = std::string(1, options.up);
    }
    return v;
}

}  // namespace volt
