// volt import SCAN -o OUT.vdb: scanned data as a volume (api/Scans.h).
#include "api/Scans.h"
#include "api/Volumes.h"
#include "tools/Command.h"

#include <algorithm>
#include <memory>
#include <stdexcept>

namespace volt::tools {
namespace {

// The help's words for the formats, from their table (volume/ScanImport.cpp).
std::string formatNames() {
    std::string names;
    for (const ScanFormat& f : api::scanFormats()) names += std::string(f.name) + ", ";
    return names + "raw";
}
std::string fileKinds() {
    std::string kinds, folders;
    for (const ScanFormat& f : api::scanFormats()) {
        for (const std::string& e : f.extensions) kinds += e + ", ";
        if (f.gzip) kinds += f.extensions[0] + ".gz, ";
        if (f.folders) folders += ", a folder of " + f.extensions[0] + " files";
    }
    return "a " + kinds + "or multi-page TIFF file" + folders + ", or a raw array";
}
// An option's help, with the formats whose rows say they read it: "...; for NIfTI".
std::string forFormats(const std::string& help, const std::string& option, std::string names = "") {
    for (const ScanFormat& f : api::scanFormats())
        if (std::find(f.options.begin(), f.options.end(), option) != f.options.end())
            names += (names.empty() ? "" : ", ") + std::string(f.name);
    return names.empty() ? help : help + "; for " + names;
}

}  // namespace

Command importCommand() {
    return {
        "import",
        "Import scanned or computed data (" + formatNames() + ") as a volume",
        {"SCAN -o OUT.vdb [--normalize] [--frame N | --select N] [--positive | --negative] [--up x|y|z]",
         "[--dims X,Y,Z --type T [--spacing DX,DY,DZ] [--big-endian] [--header-bytes B]]"},
        [](CLI::App& app) {
            struct Args {
                std::string input, output, type, dims, spacing, up = "y";
                std::size_t headerBytes = 0;
                bool bigEndian = false, normalize = false, positive = false, negative = false;
                int frame = 0;
                std::optional<int> select;
            };
            auto a = std::make_shared<Args>();
            app.add_option("scan", a->input, fileKinds())->required();
            app.add_option("-o,--output", a->output, "the .vdb file to write")->required()->check(kFileName);
            app.add_flag("--normalize", a->normalize,
                         "map the data's range to [0, 1] (default: keep the measured values)");
            app.add_option("--frame", a->frame,
                           forFormats("which volume of a 4-D series (default 0)", "--frame"))
                ->check(kNonNegative);
            app.add_option(
                   "--select", a->select,
                   forFormats("which data set of several, from 0 (a cube's orbitals or values, default 0; "
                              "a DICOM folder's series, listed when there are several)",
                              "--select"))
                ->check(kNonNegative);
            auto* positive = app.add_flag("--positive", a->positive,
                                          "keep the positive values only (a signed field's positive part)");
            app.add_flag("--negative", a->negative,
                         "keep the negative values only, negated (a signed field's negative part)")
                ->excludes(positive);
            app.add_option("--dims", a->dims, "raw: samples along x, y and z, as 256,256,128");
            app.add_option("--type", a->type,
                           "raw: uint8, int8, uint16, int16, uint32, int32, float32 or float64");
            app.add_option(
                "--spacing", a->spacing,
                forFormats("voxel size along x, y and z, as 0.5,0.5,2 (default 1,1,1, or the file's)",
                           "--spacing", "raw arrays"));
            app.add_flag("--big-endian", a->bigEndian, "raw: samples are big-endian (default little)");
            app.add_option("--up", a->up,
                           "the data's axis that points up, turned to Volt's y (medical data: z; default y, as stored)")
                ->check(CLI::IsMember({"x", "y", "z"}).description(""));
            app.add_option("--header-bytes", a->headerBytes, "raw: bytes to skip before the first sample");
            return std::function<int()>([a] {
                api::checkOutput(a->output);
                ImportOptions options;
                options.values.normalize = a->normalize;
                options.frame = a->frame;
                options.select = a->select;
                options.up = a->up[0];
                options.values.part = a->positive   ? ValueOptions::Part::Positive
                                      : a->negative ? ValueOptions::Part::Negative
                                                    : ValueOptions::Part::All;
                if (!a->dims.empty()) {
                    RawLayout raw;
                    raw.dims = triple<std::int64_t>(a->dims, "--dims");
                    if (a->type.empty())
                        throw std::runtime_error(a->input +
                                                 ": a raw array needs --type (uint8, uint16, float32, ...)");
                    raw.type = scalarTypeFromString(a->type);
                    raw.bigEndian = a->bigEndian;
                    if (!a->spacing.empty()) raw.spacing = triple<double>(a->spacing, "--spacing");
                    raw.headerBytes = a->headerBytes;
                    options.raw = raw;
                } else if (!a->type.empty() || a->bigEndian || a->headerBytes) {
                    throw std::runtime_error(
                        "--type, --big-endian and --header-bytes describe a raw array: give --dims too");
                } else if (!a->spacing.empty()) {
                    options.spacing = triple<double>(a->spacing, "--spacing");  // a TIFF stack's voxel size
                }
                api::writeVolume(api::importScan(a->input, options), a->output);
                return 0;
            });
        },
        {"volt import /usr/share/mricron/templates/ch2.nii.gz -o head.vdb   # MRI, RAS millimetres",
         "volt import exported/ -o ct.vdb --select 1                       # a DICOM folder's second series",
         "volt import density.cube -o orbital.vdb --positive               # one sign of a signed field",
         "volt import scan.raw -o scan.vdb --dims 256,256,128 --type uint16 --spacing 0.5,0.5,1"}};
}

}  // namespace volt::tools
