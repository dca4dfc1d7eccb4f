#pragma once
// Importing scanned and computed data into the native format: NIfTI-1 (.nii, .nii.gz, or a
// .hdr/.img pair), Inrimage (.inr, .inr.gz), VolVis (.slc), TIFF stacks (a multi-page .tif, or a
// folder of slices), Gaussian cube (.cube, .cube.gz), XCrySDen XSF 3-D grids (.xsf, .xsf.gz),
// DICOM (a folder, a DICOMDIR, a file of a series or a multi-frame file) and headerless raw
// arrays described on the command line. Voxel spacing (anisotropic as it comes)
// and orientation are kept in the volume's transform.
//
//   volt::Volume head = volt::importScan("ch2.nii.gz", {});
//   volt::RawLayout layout{{256, 256, 128}, volt::ScalarType::UInt16, /*bigEndian=*/true, {0.5, 0.5, 2.0}};
//   volt::Volume cells = volt::importScan("stack.raw", {.raw = layout});

#include "volume/ScanArray.h"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace volt {

struct RawLayout {
    std::array<std::int64_t, 3> dims{0, 0, 0};
    ScalarType type = ScalarType::UInt8;
    bool bigEndian = false;
    std::array<double, 3> spacing{1.0, 1.0, 1.0};
    std::size_t headerBytes = 0;  ///< bytes to skip before the first sample
};

struct ImportOptions {
    std::optional<RawLayout> raw;  ///< read the input as a raw array (any name)
    ValueOptions values;
    int frame = 0;                                 ///< which volume of a 4-D series
    /// Which data set of several, from 0: a cube's orbitals, an XSF's grids (the first when not
    /// given), a DICOM folder's series (when not given and there are several, an error lists them).
    std::optional<int> select;
    std::optional<std::array<double, 3>> spacing;  ///< TIFF: the voxel size, over what the file says
    /// The data's axis that points up ('x', 'y' or 'z'): it is turned to Volt's up, +y, keeping
    /// the frame right-handed (medical data is z-up: 'z' puts the head upright, the face to -z,
    /// as rotate = [-90, 0, 0] in a scene does). 'y': as the file has it.
    char up = 'y';
};

/// One row a format (volume/ScanImport.cpp), its reader in volume/readers/: `volt import`'s help,
/// its error for an unknown format and the README's list (checked by a test) come from here.
struct ScanFormat {
    const char* name;                     ///< "NIfTI", in the help's summary
    const char* described;                ///< "NIfTI .nii/.nii.gz/.hdr", in the list of an error
    std::vector<std::string> extensions;  ///< lower case, the first the usual one
    bool gzip;                            ///< the first extension with .gz is read too
    bool folders;                         ///< a folder is read as a stack of this format's files
    /// The options of ImportOptions its reader reads beyond `values`, by their flags ("--frame",
    /// "--select", "--spacing"): `volt import --help` says which formats each one is for.
    std::vector<std::string> options;
    ScanArray (*read)(const std::filesystem::path& path, const ImportOptions& options);
    /// Whether the format reads an input its extension does not name: a folder, or a file by its
    /// first bytes (DICOM's files often have no extension); null: none. Asked in the table's order.
    bool (*claims)(const std::filesystem::path& input) = nullptr;
};
const std::vector<ScanFormat>& scanFormats();

/// The extension that names a scan's format, lower case, seen through a trailing .gz (".nii").
std::string scanFormat(const std::filesystem::path& path);

/// Throws VolumeError "input: reason" for an unknown format, a broken or truncated file. Each
/// format is a reader in volume/readers/ and a row in ScanImport.cpp.
Volume importScan(const std::filesystem::path& input, const ImportOptions& options);

}  // namespace volt
