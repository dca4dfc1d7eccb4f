#include "tools/Commands.h"

#include "csg/CsgVolume.h"
#include "render/Renderer.h"
#include "render/SceneError.h"
#include "texture/Bake.h"
#include "texture/TextureFunctions.h"
#include "util/AtomicFile.h"
#include "util/InputChecks.h"
#include "util/Progress.h"
#include "volume/ScanImport.h"
#include "util/Stopwatch.h"
#include "util/Suggest.h"
#include "volume/VolumeFile.h"
#include "volume/VolumeInfo.h"
#include "voxelize/MeshReader.h"
#include "voxelize/VoxelizeMesh.h"
#include "volt/Version.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <sstream>

namespace volt::tools {
namespace fs = std::filesystem;

namespace {

// CLI11's own range checks print the largest double in full.
CLI::Validator numberAtLeast(double least, bool strictly, const char* what) {
    return CLI::Validator(
        [=](std::string& text) {
            char* end = nullptr;
            const double v = std::strtod(text.c_str(), &end);
            const bool ok = end != text.c_str() && *end == '\0' && std::isfinite(v) && (strictly ? v > least : v >= least);
            return ok ? std::string() : printable(text) + " is not " + what;
        },
        strictly ? "POSITIVE" : "NONNEGATIVE");
}
const CLI::Validator kPositive = numberAtLeast(0.0, true, "a positive number");
const CLI::Validator kNonNegative = numberAtLeast(0.0, false, "a number of zero or more");

struct CsgArgs {
    std::string input, output;
    csg::Overrides overrides;
};

struct VoxelizeArgs {
    std::string input, output, filter = "box";
    std::optional<double> filterRadius;
    VoxelizeSettings settings;
    bool noColor = false, noSheets = false, verbose = false;
};

struct TextureArgs {
    std::string input, texture, output;
};

struct RenderArgs {
    std::string scene, output;
};

struct ImportArgs {
    std::string input, output, type, dims, spacing;
    std::size_t headerBytes = 0;
    bool bigEndian = false, normalize = false;
    int frame = 0;
};

bool looksLikeFile(const std::string& arg, const char* extension) {
    std::error_code ec;
    return fs::is_regular_file(arg, ec) || arg.ends_with(extension);
}

int info(const std::string& path) {
    const Volume v = readVolume(path);
    std::cout << formatInfo(path, v, describe(v));
    return 0;
}

int csgCommand(const CsgArgs& a) {
    checkDestination(a.output);
    const csg::Source src = looksLikeFile(a.input, ".csg") ? csg::loadSource(a.input) : csg::inlineSource(a.input);
    const Volume v = buildVolume(src, a.overrides);
    writeVolume(v, a.output);
    return 0;
}

int textureCommand(const TextureArgs& a) {
    checkDestination(a.output);
    const csg::Source src = looksLikeFile(a.texture, ".texture") ? csg::loadSource(a.texture) : csg::inlineSource(a.texture);
    const SolidTexturePtr texture = parseTexture(src);
    writeVolume(bakeTexture(readVolume(a.input), *texture), a.output);
    return 0;
}

int voxelizeCommand(VoxelizeArgs a) {
    a.settings.filter.kind = filterKindFromString(a.filter);
    if (a.filterRadius) a.settings.filter.radius = *a.filterRadius;
    a.settings.color = !a.noColor;
    a.settings.sheets = !a.noSheets;
    checkDestination(a.output);
    Stopwatch clock;
    const TriangleMesh mesh = readMesh(a.input, MeshReadOptions{.textures = !a.noColor});
    const double readSeconds = clock.lap();
    VoxelizeReport report;
    const Volume volume = voxelizeMesh(mesh, a.settings, a.input, &report);
    report.readSeconds = readSeconds;
    clock.lap();
    writeVolume(volume, a.output);
    report.writeSeconds = clock.lap();
    if (a.verbose || stderrIsTerminal()) std::fputs(formatReport(report).c_str(), stderr);
    return 0;
}

// Ends the process once its output is written, without freeing what it built: taking apart a
// render's index and volume trees piece by piece took 15 ms of a 1024^3 render and 50 ms at
// 2048^3, and the kernel takes the address space back whole. Returns only in the sanitizer build,
// whose leak check runs at a normal exit.
void endWithoutTeardown() {
#ifndef __SANITIZE_ADDRESS__
    std::fflush(nullptr);
    std::_Exit(0);
#endif
}

int renderCommand(const RenderArgs& a) {
    checkDestination(a.output);
    const Scene scene = buildScene(loadSceneDesc(a.scene));
    const Image image = render(scene);
    writeImage(image, a.output);
    endWithoutTeardown();
    return 0;
}

// "256,256,128" or "256x256x128" as three positive numbers.
template <typename T>
std::array<T, 3> triple(const std::string& text, const char* option) {
    std::string s = text;
    std::replace(s.begin(), s.end(), 'x', ',');
    std::istringstream in(s);
    std::array<T, 3> v{};
    char comma = 0;
    if (!(in >> v[0] >> comma >> v[1] >> comma >> v[2]) || !in.eof() || v[0] <= 0 || v[1] <= 0 || v[2] <= 0)
        throw std::runtime_error(std::string(option) + " '" + text + "' is not three positive numbers such as 256,256,128");
    return v;
}

int importCommand(const ImportArgs& a) {
    checkDestination(a.output);
    ImportOptions options;
    options.values.normalize = a.normalize;
    options.frame = a.frame;
    if (!a.dims.empty()) {
        RawLayout raw;
        raw.dims = triple<std::int64_t>(a.dims, "--dims");
        if (a.type.empty()) throw std::runtime_error(a.input + ": a raw array needs --type (uint8, uint16, float32, ...)");
        raw.type = scalarTypeFromString(a.type);
        raw.bigEndian = a.bigEndian;
        if (!a.spacing.empty()) raw.spacing = triple<double>(a.spacing, "--spacing");
        raw.headerBytes = a.headerBytes;
        options.raw = raw;
    } else if (!a.type.empty() || a.bigEndian || a.headerBytes) {
        throw std::runtime_error("--type, --big-endian and --header-bytes describe a raw array: give --dims too");
    } else if (!a.spacing.empty()) {
        options.spacing = triple<double>(a.spacing, "--spacing");  // a TIFF stack's voxel size
    }
    writeVolume(importScan(a.input, options), a.output);
    return 0;
}

// A usage error, with the closest subcommand or option as a hint.
int usageError(const CLI::App& app, const CLI::ParseError& e, int argc, char** argv) {
    std::string message = e.what();
    const CLI::App* where = &app;
    for (const CLI::App* sub : app.get_subcommands()) where = sub;
    std::vector<std::string> names;
    for (const CLI::Option* o : where->get_options())
        for (const std::string& n : o->get_lnames()) names.push_back("--" + n);
    // CLI11 says "The following argument was not expected: --x" for an unknown flag.
    for (int i = 1; i < argc && message.find("not expected") != std::string::npos; ++i) {
        const std::string arg = argv[i], flag = arg.substr(0, arg.find('='));
        if (arg.rfind("--", 0) == 0 && message.find(arg) != std::string::npos &&
            std::find(names.begin(), names.end(), flag) == names.end()) {
            message += didYouMean(flag, names);
            break;
        }
    }
    const std::string help = where == &app ? "volt --help" : "volt " + where->get_name() + " --help";
    std::fprintf(stderr, "volt: %s; see '%s'\n", message.c_str(), help.c_str());
    return 2;
}

}  // namespace

int run(int argc, char** argv) {
    CLI::App app{"Volt: volume graphics and volumetric ray tracing", "volt"};
    app.set_version_flag("--version", std::string("volt ") + kVersion);
    app.require_subcommand(1);
    app.fallthrough(false);

    std::string infoPath;
    auto* infoCmd = app.add_subcommand("info", "Print what is in a volume file");
    infoCmd->add_option("file", infoPath, "a .vdb file")->required();

    CsgArgs csgArgs;
    auto* csgCmd = app.add_subcommand("csg", "Build a volume from a CSG expression or a .csg file");
    csgCmd->add_option("model", csgArgs.input, "an expression such as 'sphere(radius=20)' or a .csg file")->required();
    csgCmd->add_option("-o,--output", csgArgs.output, "the .vdb file to write")->required();
    csgCmd->add_option("--voxel-size", csgArgs.overrides.voxelSize, "world units per voxel (overrides the file's)")
        ->check(kPositive);
    csgCmd->add_option("--filter", csgArgs.overrides.filter, "volume-sampling filter: box, tent or gaussian")
        ->check(CLI::IsMember({"box", "tent", "gaussian"}));
    csgCmd->add_option("--filter-radius", csgArgs.overrides.filterRadius, "filter radius in voxels")
        ->check(kPositive);

    TextureArgs tex;
    auto* texCmd = app.add_subcommand("texture", "Bake a solid texture into a volume's color grid");
    texCmd->add_option("volume", tex.input, "the .vdb file to color")->required();
    texCmd->add_option("texture", tex.texture, "an expression such as 'marble(scale = 4)' or a .texture file")->required();
    texCmd->add_option("-o,--output", tex.output, "the .vdb file to write")->required();

    VoxelizeArgs vox;
    auto* voxCmd = app.add_subcommand("voxelize", "Volume-sample a mesh (OBJ, PLY, STL, OFF, glTF) with its colors");
    voxCmd->add_option("mesh", vox.input, "the mesh file")->required();
    voxCmd->add_option("-o,--output", vox.output, "the .vdb file to write")->required();
    auto* res = voxCmd->add_option("--resolution", vox.settings.resolution,
                                   "voxels along the longest side of the bounding box (default 256)")
                    ->check(CLI::Range(1, 1 << 20));
    voxCmd->add_option("--voxel-size", vox.settings.voxelSize, "world units per voxel")
        ->check(kPositive)
        ->excludes(res);
    voxCmd->add_option("--filter", vox.filter, "volume-sampling filter: box, tent or gaussian (default box)")
        ->check(CLI::IsMember({"box", "tent", "gaussian"}));
    voxCmd->add_option("--filter-radius", vox.filterRadius, "filter radius in voxels (default 3)")->check(kPositive);
    voxCmd->add_option("--padding", vox.settings.paddingVoxels,
                       "voxels computed around the bounding box (default: filter radius + 1)")
        ->check(kNonNegative);
    auto* shell = voxCmd->add_option("--shell", vox.settings.shell,
                                     "make every face a shell this thick (world units), centered on it: a hollow object")
                      ->check(kPositive);
    voxCmd->add_option("--sheet-thickness", vox.settings.sheetThickness,
                       "thickness of the shells that open sheets become (world units; default: the thinnest that stays "
                       "closed, 2.4 voxels with the box filter)")
        ->check(kPositive)
        ->excludes(shell);
    voxCmd->add_flag("--no-sheets", vox.noSheets, "sign open sheets by the winding number too, as closed parts")->excludes(shell);
    voxCmd->add_flag("--no-color", vox.noColor, "do not make a color grid");
    voxCmd->add_flag("--verbose", vox.verbose, "print what was read, repaired and sampled, also off a terminal");

    RenderArgs renderArgs;
    auto* renderCmd = app.add_subcommand("render", "Ray trace a scene file to an image");
    renderCmd->add_option("scene", renderArgs.scene, "a scene .toml file")->required();
    renderCmd->add_option("-o,--output", renderArgs.output, "the image to write (.png, .exr, .tif, .jpg)")->required();

    ImportArgs imp;
    auto* importCmd = app.add_subcommand("import", "Import scanned data (NIfTI, Inrimage, VolVis SLC, TIFF stacks, raw) as a volume");
    importCmd->add_option("scan", imp.input, "a .nii, .nii.gz, .hdr, .inr, .inr.gz, .slc or multi-page .tif file, a folder of .tif slices, or a raw array")->required();
    importCmd->add_option("-o,--output", imp.output, "the .vdb file to write")->required();
    importCmd->add_flag("--normalize", imp.normalize, "map the data's range to [0, 1] (default: keep the measured values)");
    importCmd->add_option("--frame", imp.frame, "which volume of a 4-D series (default 0)")->check(kNonNegative);
    importCmd->add_option("--dims", imp.dims, "raw: samples along x, y and z, as 256,256,128");
    importCmd->add_option("--type", imp.type, "raw: uint8, int8, uint16, int16, uint32, int32, float32 or float64");
    importCmd->add_option("--spacing", imp.spacing, "raw or TIFF: voxel size along x, y and z, as 0.5,0.5,2 (default 1,1,1, or the TIFF's)");
    importCmd->add_flag("--big-endian", imp.bigEndian, "raw: samples are big-endian (default little)");
    importCmd->add_option("--header-bytes", imp.headerBytes, "raw: bytes to skip before the first sample");

    // An unknown first word is a misspelled subcommand, not a positional argument.
    if (argc > 1 && argv[1][0] != '-') {
        std::vector<std::string> names;
        for (const CLI::App* sub : app.get_subcommands({})) names.push_back(sub->get_name());
        if (std::find(names.begin(), names.end(), argv[1]) == names.end()) {
            std::fprintf(stderr, "volt: unknown command '%s'%s; see 'volt --help'\n", argv[1],
                         didYouMean(argv[1], names).c_str());
            return 2;
        }
    }
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
        return usageError(app, e, argc, argv);
    }

    try {
        if (infoCmd->parsed()) return info(infoPath);
        if (csgCmd->parsed()) return csgCommand(csgArgs);
        if (texCmd->parsed()) return textureCommand(tex);
        if (voxCmd->parsed()) return voxelizeCommand(vox);
        if (renderCmd->parsed()) return renderCommand(renderArgs);
        if (importCmd->parsed()) return importCommand(imp);
    } catch (const std::bad_alloc&) {
        std::fprintf(stderr, "volt: out of memory: the job needs more than this machine could give it\n");
        return 1;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "volt: %s\n", oneLine(e.what()).c_str());
        return 1;
    }
    return 0;
}

}  // namespace volt::tools
