// End-to-end tests of the volt binary: real processes, real files.
#include "TempDir.h"
#include "mesh/MeshReader.h"
#include "support/RunVolt.h"
#include "volume/ScanImport.h"

#include <OpenImageIO/imageio.h>

#include <gtest/gtest.h>

#include <cctype>
#include <fstream>
#include <iterator>
#include <sstream>

namespace volt {
namespace {

using test::lines;
using test::Result;
using test::TempDir;
using test::volt;

TEST(Cli, VersionAndHelp) {
    EXPECT_EQ(volt("--version").output.rfind("volt 0.", 0), 0u);
    const Result help = volt("--help");
    EXPECT_EQ(help.code, 0);
    for (const char* sub : {"info", "csg", "render"}) EXPECT_NE(help.output.find(sub), std::string::npos);
    const Result sub = volt("csg --help");
    EXPECT_EQ(sub.code, 0);
    EXPECT_NE(sub.output.find("--voxel-size"), std::string::npos);
}

// Only `volt serve` speaks HTTP: the server and the OpenSSL and brotli that Debian's cpp-httplib
// links are a plugin (navigator/ServePlugin.h), so no other command pays their relocations at
// start-up; the plugin's errors still come out as one line.
TEST(Cli, OnlyServeLoadsTheHttpServer) {
    const Result ldd = test::shell(std::string("ldd ") + VOLT_BINARY);
    ASSERT_EQ(ldd.code, 0) << ldd.output;
    EXPECT_NE(ldd.output.find("libopenvdb"), std::string::npos) << ldd.output;
    // Nor GDCM and its codecs, which only a DICOM import loads (libvolt_dicom.so).
    for (const char* lib : {"httplib", "libssl", "libcrypto", "brotli", "libgdcm", "libopenjp2", "libCharLS"})
        EXPECT_EQ(ldd.output.find(lib), std::string::npos) << lib << " in\n" << ldd.output;
    TempDir dir;
    test::expectRefused("serve " + (dir / "none.toml").string(),
                        (dir / "none.toml").string() + ": no such scene file", dir / "none-view.png");
}

// `volt help CMD` is `volt CMD --help`; each command's help has examples, names option values as
// its synopsis does, and none of CLI11's own words for types (INT, TEXT, REQUIRED, Excludes).
TEST(Cli, HelpIsInVoltsWordsWithExamples) {
    EXPECT_EQ(volt("help").output, volt("--help").output);
    for (const char* command : {"voxelize", "csg", "texture", "import", "render", "info", "mesh", "serve"}) {
        const Result help = volt(std::string("help ") + command);
        EXPECT_EQ(help.code, 0) << command;
        EXPECT_EQ(help.output, volt(std::string(command) + " --help").output) << command;
        const std::size_t examples = help.output.find("\nExamples:\n  volt " + std::string(command) + " ");
        EXPECT_NE(examples, std::string::npos) << help.output;
        for (const char* cli11 : {" INT ", "INT:", " UINT", " FLOAT", " TEXT ", "TEXT:", "REQUIRED", "Excludes",
                                  "NONNEGATIVE"})
            EXPECT_EQ(help.output.find(cli11), std::string::npos) << command << ": " << cli11 << " in\n" << help.output;
    }
    const Result render = volt("help render");
    EXPECT_NE(render.output.find("  --samples N "), std::string::npos) << render.output;
    EXPECT_NE(render.output.find("-o,--output IMAGE.png (required)"), std::string::npos) << render.output;
    EXPECT_NE(volt("--help").output.find("numbered frames or a video"), std::string::npos);
    EXPECT_NE(volt("help voxelize").output.find("--no-sheets (not with --shell, --open-shells)"), std::string::npos);
    EXPECT_EQ(volt("help nonsense").code, 2);
}

// The man page and the bash completion come from the command table: every command and every
// option of it is in both; the page is roff that groff reads without a warning, and the
// completion completes a command and an option in a real bash.
TEST(Cli, TheManPageAndTheCompletionHoldEveryCommandAndOption) {
    const Result man = volt("--man");
    ASSERT_EQ(man.code, 0);
    const Result completion = volt("--bash-completion");
    ASSERT_EQ(completion.code, 0);
    for (const char* command : {"voxelize", "csg", "texture", "import", "render", "info", "mesh", "serve"}) {
        EXPECT_NE(man.output.find(std::string(".SS ") + command + "\n"), std::string::npos) << command;
        EXPECT_NE(completion.output.find(std::string("    ") + command + ") opts=\""), std::string::npos) << command;
        // The options as the help lists them: "  --name" at the start of a line.
        const std::string help = volt(std::string("help ") + command).output;
        for (std::size_t at = help.find("\n  --"); at != std::string::npos; at = help.find("\n  --", at + 1)) {
            const std::string option = help.substr(at + 3, help.find_first_of(" \n", at + 3) - at - 3);
            if (option == "--help") continue;
            std::string escaped;
            for (const char c : option) escaped += c == '-' ? std::string("\\-") : std::string(1, c);
            EXPECT_NE(man.output.find(escaped), std::string::npos) << command << " " << option;
            EXPECT_NE(completion.output.find(option + " "), std::string::npos) << command << " " << option;
        }
    }
    if (test::shell("command -v groff").code == 0) {
        TempDir dir;
        const auto page = dir.write("volt.1", man.output);
        const Result groff = test::shell("groff -man -Tutf8 -ww -z " + page.string());
        EXPECT_EQ(groff.output, "") << "groff's warnings";
    }
    TempDir dir;
    const auto script = dir.write("volt.bash", completion.output);
    const Result bash = test::shell("bash -c 'source " + script.string() +
                                    "; COMP_WORDS=(volt ren); COMP_CWORD=1; _volt; echo \"${COMPREPLY[*]}\"; "
                                    "COMP_WORDS=(volt voxelize --res); COMP_CWORD=2; _volt; echo \"${COMPREPLY[*]}\"'");
    EXPECT_EQ(bash.output, "render\n--resolution\n");
}

// The command table (tools/Command.h) gives the help's synopses; the README's command list must
// be the same text, and each synopsis must name every option its command takes.
TEST(Cli, TheReadmeAndTheHelpListTheSameCommandsAndOptions) {
    const std::string help = volt("--help").output;
    const std::size_t from = help.find("\nvolt ");
    ASSERT_NE(from, std::string::npos) << help;
    std::string synopses = help.substr(from + 1);
    while (!synopses.empty() && synopses.back() == '\n') synopses.pop_back();
    std::ifstream in(std::string(VOLT_SOURCE_DIR) + "/README.md");
    const std::string readme((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::size_t section = readme.find("## The command line\n\n```\n");
    ASSERT_NE(section, std::string::npos);
    const std::size_t start = section + std::string("## The command line\n\n```\n").size();
    EXPECT_EQ(readme.substr(start, readme.find("\n```", start) - start), synopses)
        << "README.md's command list";

    std::istringstream subs(help.substr(help.find("Subcommands:"), from - help.find("Subcommands:")));
    std::string line;
    std::getline(subs, line);
    int commands = 0;
    while (std::getline(subs, line)) {
        std::istringstream words(line);
        std::string name;
        if (!(words >> name)) continue;
        ++commands;
        // Its synopsis: the line "volt NAME ..." and the indented lines after it.
        const std::size_t at = synopses.find("volt " + name + " ");
        ASSERT_NE(at, std::string::npos) << name;
        std::string mine = synopses.substr(at, synopses.find("\nvolt ", at) - at);
        const std::string usage = volt(name + " --help").output,
                          options = usage.substr(0, usage.find("\nvolt "));
        for (std::size_t i = options.find("--"); i != std::string::npos; i = options.find("--", i + 2)) {
            std::size_t end = i + 2;
            while (end < options.size() &&
                   (std::isalnum(static_cast<unsigned char>(options[end])) || options[end] == '-'))
                ++end;
            const std::string option = options.substr(i, end - i);
            // Or every subcommand's, on the line "volt SUBCOMMAND ... [--threads N]".
            const std::string everyone = synopses.substr(synopses.find("volt SUBCOMMAND ..."));
            const bool named = mine.find(option) != std::string::npos ||
                               everyone.substr(0, everyone.find('\n')).find(option) != std::string::npos ||
                               (option == "--output" && mine.find(" -o ") != std::string::npos);
            if (option == "--help") continue;
            EXPECT_TRUE(named) << "volt " << name << "'s synopsis lacks " << option;
        }
    }
    EXPECT_EQ(commands, 8);
}

// The formats' tables (volume/ScanImport.cpp, mesh/MeshReader.cpp) give readers, help and
// errors; the README's list of formats must name every row of them, with each scan extension.
TEST(Cli, TheReadmeNamesEveryFormatOfTheTables) {
    std::ifstream in(std::string(VOLT_SOURCE_DIR) + "/README.md");
    const std::string readme((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::size_t from = readme.find("\n## Formats\n");
    ASSERT_NE(from, std::string::npos);
    const std::string formats = readme.substr(from, readme.find("\n## ", from + 1) - from);
    const std::size_t scans = formats.find("- Scans"), meshes = formats.find("- Meshes");
    ASSERT_NE(scans, std::string::npos);
    ASSERT_NE(meshes, std::string::npos);
    const std::string scanLine = formats.substr(scans, formats.find("\n- ", scans + 1) - scans);
    const std::string meshLine = formats.substr(meshes, formats.find("\n- ", meshes + 1) - meshes);
    int rows = 0;
    for (const ScanFormat& f : scanFormats()) {
        ++rows;
        const std::string name = f.name;
        EXPECT_NE(scanLine.find(name.substr(0, name.find(' '))), std::string::npos) << name;
        for (const std::string& e : f.extensions) EXPECT_NE(scanLine.find("`" + e), std::string::npos) << e;
        if (f.gzip) {
            EXPECT_NE(scanLine.find("`" + f.extensions[0] + ".gz`"), std::string::npos) << name;
        }
    }
    for (const MeshFormat& f : meshFormats()) {
        ++rows;
        EXPECT_NE(meshLine.find(f.name), std::string::npos) << f.name;
    }
    EXPECT_GE(rows, 11);
    // And the help says what the tables hold: each scan format's name in `volt import --help`.
    const std::string help = volt("import --help").output;
    for (const ScanFormat& f : scanFormats()) EXPECT_NE(help.find(f.name), std::string::npos) << f.name;
}

TEST(Cli, UnknownCommandAndFlagGetHints) {
    const Result cmd = volt("rendr scene.toml");
    EXPECT_EQ(cmd.code, 2);
    EXPECT_EQ(cmd.output, "volt: unknown command 'rendr' (did you mean 'render'?); see 'volt --help'\n");
    const Result flag = volt("csg 'sphere(1)' -o x.vdb --voxel-sise 2");
    EXPECT_EQ(flag.code, 2);
    EXPECT_NE(flag.output.find("(did you mean '--voxel-size'?)"), std::string::npos) << flag.output;
    EXPECT_NE(flag.output.find("see 'volt csg --help'"), std::string::npos) << flag.output;
    EXPECT_EQ(lines(flag.output), 1u);
    // The misspelled flag is the mistake, not the words CLI11 took for its values.
    const Result before = volt("render --sampels 3 x.toml -o x.png");
    EXPECT_EQ(before.code, 2);
    EXPECT_EQ(before.output, "volt: unknown option '--sampels' (did you mean '--samples'?); see 'volt render --help'\n");
}

TEST(Cli, InfoOnBadFilesIsOneLineAndExitOne) {
    TempDir dir;
    const auto p = dir.write("bad.vdb", "hello");
    const Result r = volt("info " + p.string());
    EXPECT_EQ(r.code, 1);
    EXPECT_EQ(r.output, "volt: " + p.string() + ": not a VDB file\n");
    EXPECT_EQ(volt("info " + (dir / "none.vdb").string()).code, 1);
}

TEST(Cli, CsgErrorWritesNoFile) {
    TempDir dir;
    const Result r = volt("csg 'sphere(radius=)' -o " + (dir / "s.vdb").string());
    EXPECT_EQ(r.code, 1);
    EXPECT_EQ(r.output, "volt: <expr>:15: expected an expression, found ')'\n");
    EXPECT_EQ(dir.fileCount(), 0u);
}

// A warning is a line on standard error and the model is built; with --werror it is the error.
TEST(Cli, CsgWarningsAndWerror) {
    TempDir dir;
    const auto model = dir.write("part.csg", "voxel_sise = 0.5\nsphere(4)\n");
    const std::string what = "'voxel_sise' is bound but never used (did you mean the setting 'voxel_size'?)";
    const Result built = volt("csg " + model.string() + " -o " + (dir / "part.vdb").string());
    EXPECT_EQ(built.code, 0);
    EXPECT_EQ(built.output, "volt: " + model.string() + ":1:1: warning: " + what + "\n");
    EXPECT_TRUE(std::filesystem::exists(dir / "part.vdb"));
    const Result refused =
        volt("csg " + model.string() + " -o " + (dir / "strict.vdb").string() + " --werror");
    EXPECT_EQ(refused.code, 1);
    EXPECT_EQ(refused.output, "volt: " + model.string() + ":1:1: " + what + " (--werror)\n");
    EXPECT_FALSE(std::filesystem::exists(dir / "strict.vdb"));
}

TEST(Cli, CsgFileErrorNamesFileLineAndColumn) {
    TempDir dir;
    const auto model = dir.write(
        "part.csg",
        "r = 4\n# a ball with a bite\ndifference(sphere(r), translate([r, 0, 0], sphere(radios = 2)))\n");
    const Result r = volt("csg " + model.string() + " -o " + (dir / "part.vdb").string());
    EXPECT_EQ(r.code, 1);
    EXPECT_EQ(r.output, "volt: " + model.string() +
                            ":3:51: sphere() has no argument 'radios' (did you mean 'radius'?)\n");
    EXPECT_FALSE(std::filesystem::exists(dir / "part.vdb"));
    // A ')' missing at the end of a line is reported at its '(', not at the next line alone.
    const auto open = dir.write("open.csg", "union(sphere(3),\n   box([1, 2, 3])\nsphere(2)\n");
    test::expectRefused("csg " + open.string() + " -o " + (dir / "open.vdb").string(),
                        open.string() + ":1:6: this '(' is not closed: expected ')' before 'sphere' at line 3, column 1",
                        dir / "open.vdb");
    // A function's body on the line after its '='.
    const auto def = dir.write("def.csg", "def ball(r) =\n    sphere(r)\nball(3)\n");
    EXPECT_EQ(volt("csg " + def.string() + " -o " + (dir / "def.vdb").string()).code, 0);
}

TEST(Cli, TextureBakesAColorGridFromAnExpressionOrAFile) {
    TempDir dir;
    const std::string ball = (dir / "ball.vdb").string(), out = (dir / "marble.vdb").string();
    ASSERT_EQ(volt("csg 'sphere(4)' --voxel-size 0.5 -o " + ball).code, 0);
    const Result r =
        volt("texture " + ball + " 'marble(scale = 2, colors = [[1, 1, 1], [0.2, 0.2, 0.2]])' -o " + out);
    ASSERT_EQ(r.code, 0) << r.output;
    EXPECT_EQ(r.output, "");  // quiet when not on a terminal
    const Result info = volt("info " + out);
    EXPECT_NE(info.output.find("grid 'color' (vec3s)"), std::string::npos) << info.output;
    // A texture file with a typo: file, line and column; no output written.
    const auto file =
        dir.write("wood.texture", "rings = wood(scale = 1)\nmix(rings, marble(), noize(scale = 3))\n");
    const Result bad = volt("texture " + ball + " " + file.string() + " -o " + (dir / "bad.vdb").string());
    EXPECT_EQ(bad.code, 1);
    EXPECT_EQ(bad.output,
              "volt: " + file.string() + ":2:22: unknown function 'noize' (did you mean 'noise'?)\n");
    EXPECT_FALSE(std::filesystem::exists(dir / "bad.vdb"));
}

TEST(Cli, CsgTooFineForMemoryIsRefused) {
    TempDir dir;
    // Some 2 TB of band at this voxel size, far beyond any machine that runs the tests.
    const Result r = volt("csg 'sphere(20)' --voxel-size 0.0005 -o " + (dir / "s.vdb").string());
    EXPECT_EQ(r.code, 1);
    EXPECT_EQ(r.output.rfind("volt: <expr>: at this voxel size the volume would need more than the ", 0), 0u)
        << r.output;
    EXPECT_EQ(dir.fileCount(), 0u);
}

// [camera] fit frames the model, not the floor under it: a polygon is left out unless its own
// `fit` is true, and one line says so; --verbose prints the camera fit chose, as scene keys.
TEST(Cli, FitFramesTheModelNotItsFloorAndSaysSo) {
    TempDir dir;
    const Result csg = volt("csg 'sphere(radius=10)' --voxel-size 0.5 -o " + (dir / "ball.vdb").string());
    ASSERT_EQ(csg.code, 0) << csg.output;
    dir.write("scene.toml", R"([image]
width = 40
height = 40
[camera]
eye = [0, 20, -100]
fov = 30
fit = true
[[light]]
position = [0, 100, -100]
[[object]]
volume = "ball.vdb"
[[object]]
name = "floor"
shape = "polygon"
vertices = [[-200, -12, -200], [200, -12, -200], [200, -12, 200], [-200, -12, 200]]
)");
    // The eye's distance from what it looks at, from the --verbose line.
    auto distance = [](const std::string& out) {
        double e[3], l[3];
        const std::size_t at = out.find("camera (fit): eye = [");
        if (at == std::string::npos ||
            std::sscanf(out.c_str() + at, "camera (fit): eye = [%lf, %lf, %lf], look_at = [%lf, %lf, %lf]", &e[0],
                        &e[1], &e[2], &l[0], &l[1], &l[2]) != 6)
            return -1.0;
        return std::sqrt((e[0] - l[0]) * (e[0] - l[0]) + (e[1] - l[1]) * (e[1] - l[1]) + (e[2] - l[2]) * (e[2] - l[2]));
    };
    const std::string scene = (dir / "scene.toml").string(), image = (dir / "out.png").string();
    const Result model = volt("render " + scene + " -o " + image + " --verbose");
    ASSERT_EQ(model.code, 0) << model.output;
    EXPECT_NE(model.output.find("volt render: scene.toml: [camera] fit leaves out the polygon 'floor' (fit = true on "
                                "it frames it)\n"),
              std::string::npos)
        << model.output;
    // The ball's box (half-diagonal about 13 * sqrt(3)) less the 5% margin fills a 30-degree view:
    // about 22.5 / 0.95 / sin(15 degrees) = 92 away.
    const double near = distance(model.output);
    EXPECT_GT(near, 70.0) << model.output;
    EXPECT_LT(near, 110.0) << model.output;
    const Result both = volt("render " + scene + " -o " + image + " --verbose --set object.floor.fit=true");
    ASSERT_EQ(both.code, 0) << both.output;
    EXPECT_EQ(both.output.find("leaves out"), std::string::npos) << both.output;
    EXPECT_GT(distance(both.output), 1000.0) << both.output;  // the 400-wide floor framed too
    const Result quiet = volt("render " + scene + " -o " + image + " --set camera.margin=0.2");
    ASSERT_EQ(quiet.code, 0) << quiet.output;
    EXPECT_EQ(quiet.output.find("camera (fit)"), std::string::npos) << "only with --verbose";
    test::expectRefused("render " + scene + " -o " + (dir / "none.png").string() + " --set camera.margin=1",
                        "--set camera.margin=1: [camera] margin must be at least 0 and below 1",
                        dir / "none.png");
}

// An orbit animation renders its frames from around the model: frames of a ball off the
// orbit's center differ, and a whole turn's first and last frames are neighbours, not copies.
TEST(Cli, AnOrbitRendersItsFramesAroundTheModel) {
    TempDir dir;
    ASSERT_EQ(volt("csg 'translate([8, 0, 0], sphere(radius=6))' --voxel-size 0.5 -o " + (dir / "ball.vdb").string()).code,
              0);
    dir.write("orbit.toml", R"([animation]
frames = 4
[image]
width = 32
height = 32
[camera]
orbit = { center = [0, 0, 0], radius = 60, height = 10 }
fov = 40
[[light]]
position = [0, 100, 0]
[[object]]
volume = "ball.vdb"
)");
    const Result r = volt("render " + (dir / "orbit.toml").string() + " -o " + (dir / "f-%04d.png").string());
    ASSERT_EQ(r.code, 0) << r.output;
    std::string frames[4];
    for (int f = 0; f < 4; ++f) {
        char name[32];
        std::snprintf(name, sizeof name, "f-%04d.png", f);
        std::ifstream in(dir / name, std::ios::binary);
        frames[f] = {std::istreambuf_iterator<char>(in), {}};
        ASSERT_GT(frames[f].size(), 100u) << name;
    }
    for (int f = 1; f < 4; ++f) EXPECT_NE(frames[f], frames[0]) << f;
    // Cyclic keys through the CLI: the field of view opens and closes again, frames 1 and 3 alike.
    dir.write("cyclic.toml", R"([animation]
frames = 4
[image]
width = 32
height = 32
[camera]
eye = [0, 10, -60]
fov = { keys = [[0, 30], [2, 60]], interpolation = "cyclic" }
[[light]]
position = [0, 100, 0]
[[object]]
volume = "ball.vdb"
)");
    ASSERT_EQ(volt("render " + (dir / "cyclic.toml").string() + " -o " + (dir / "c-%04d.png").string()).code, 0);
    auto bytes = [&](const char* name) {
        std::ifstream in(dir / name, std::ios::binary);
        return std::string(std::istreambuf_iterator<char>(in), {});
    };
    EXPECT_EQ(bytes("c-0001.png"), bytes("c-0003.png"));
    EXPECT_NE(bytes("c-0000.png"), bytes("c-0002.png"));
}

// volt mesh: the isosurface as a mesh other tools read; voxelized again it is the volume it
// came from, with its colors; the enclosed volume is the sphere's.
TEST(Cli, MeshWritesTheIsosurfaceThatVoxelizesBack) {
    TempDir dir;
    const std::string ball = (dir / "ball.vdb").string();
    ASSERT_EQ(volt("csg 'sphere(radius=10)' --voxel-size 0.5 -o " + ball).code, 0);
    const Result obj = volt("mesh " + ball + " -o " + (dir / "ball.obj").string() + " --verbose");
    ASSERT_EQ(obj.code, 0) << obj.output;
    // The OBJ's enclosed volume by the divergence theorem: outward normals make it positive.
    std::ifstream in(dir / "ball.obj");
    std::vector<openvdb::Vec3d> v;
    double volume = 0.0;
    std::size_t triangles = 0;
    for (std::string line; std::getline(in, line);) {
        double x, y, z;
        unsigned a, b, c;
        if (std::sscanf(line.c_str(), "v %lf %lf %lf", &x, &y, &z) == 3) v.emplace_back(x, y, z);
        if (std::sscanf(line.c_str(), "f %u %u %u", &a, &b, &c) == 3)
            volume += v.at(a - 1).dot(v.at(b - 1).cross(v.at(c - 1))) / 6.0, ++triangles;
    }
    EXPECT_NEAR(volume / (4.0 / 3.0 * M_PI * 1000.0), 1.0, 0.01);
    EXPECT_NE(obj.output.find(std::to_string(triangles) + " triangles"), std::string::npos) << obj.output;
    // Voxelized again: the same sphere.
    const std::string again = (dir / "again.vdb").string();
    ASSERT_EQ(volt("voxelize " + (dir / "ball.obj").string() + " --voxel-size 0.5 -o " + again).code, 0);
    EXPECT_NE(volt("info " + again).output.find("surface at 0.5, world bounds: [-10"), std::string::npos);
    // Colors go out as PLY vertex colors and come back as a color grid; adaptivity merges flat parts.
    const std::string painted = (dir / "painted.vdb").string();
    ASSERT_EQ(volt("texture " + ball + " 'checker(size = 4)' -o " + painted).code, 0);
    const Result ply = volt("mesh " + painted + " -o " + (dir / "painted.ply").string() + " --verbose --adaptivity 0.3");
    ASSERT_EQ(ply.code, 0) << ply.output;
    std::size_t fewer = 0;
    ASSERT_EQ(std::sscanf(ply.output.c_str() + ply.output.find(", ") + 2, "%zu triangles", &fewer), 1) << ply.output;
    EXPECT_LT(fewer, triangles);
    ASSERT_EQ(volt("voxelize " + (dir / "painted.ply").string() + " --voxel-size 0.5 -o " + again).code, 0);
    EXPECT_NE(volt("info " + again).output.find("grid 'color'"), std::string::npos);
    // glTF (tinygltf): the same surface and its colors back; another tool reads it too.
    ASSERT_EQ(volt("mesh " + painted + " -o " + (dir / "painted.glb").string()).code, 0);
    ASSERT_EQ(volt("voxelize " + (dir / "painted.glb").string() + " --voxel-size 0.5 -o " + again).code, 0);
    const std::string fromGlb = volt("info " + again).output;
    EXPECT_NE(fromGlb.find("surface at 0.5, world bounds: [-10"), std::string::npos) << fromGlb;
    EXPECT_NE(fromGlb.find("grid 'color'"), std::string::npos) << fromGlb;
    if (test::shell("command -v assimp").code == 0) {
        const Result assimp = test::shell("assimp info " + (dir / "painted.glb").string());
        EXPECT_NE(assimp.output.find("Faces:              " + std::to_string(triangles)), std::string::npos)
            << assimp.output;
    }
    // A scan has no surface of its own; a format not written is refused; neither leaves a file.
    std::string bytes(8 * 8 * 8, char(10));
    const auto raw = dir.write("scan.raw", bytes);
    const std::string scan = (dir / "scan.vdb").string();
    ASSERT_EQ(volt("import " + raw.string() + " --dims 8,8,8 --type uint8 -o " + scan).code, 0);
    test::expectRefused("mesh " + scan + " -o " + (dir / "scan.obj").string(),
                        scan + ": a scan has no surface of its own: give the isovalue (--isovalue V)",
                        dir / "scan.obj");
    test::expectRefused("mesh " + ball + " -o " + (dir / "ball.stl").string(),
                        (dir / "ball.stl").string() + ": a mesh is written as .obj, .ply, .glb or .gltf",
                        dir / "ball.stl");
}

// volt import --up z stands a z-up scan upright, face to -z: rendered without a rotation it is
// the image a scene with rotate = [-90, 0, 0] makes of the plain import.
TEST(Cli, ImportUpZStandsAScanUpright) {
    const std::filesystem::path head = "/usr/share/mricron/templates/ch2bet.nii.gz";
    if (!std::filesystem::exists(head)) GTEST_SKIP() << "needs mricron-data";
    TempDir dir;
    ASSERT_EQ(volt("import " + head.string() + " -o " + (dir / "plain.vdb").string()).code, 0);
    ASSERT_EQ(volt("import " + head.string() + " --up z -o " + (dir / "up.vdb").string()).code, 0);
    const std::string scene = R"([image]
width = 64
height = 64
[camera]
eye = [-250, 80, -300]
look_at = [0, 10, 0]
fov = 40
[[light]]
position = [-200, 300, -300]
[[object]]
isovalue = 60
)";
    dir.write("plain.toml", scene + "volume = \"plain.vdb\"\ntransform = { rotate = [-90, 0, 0] }\n");
    dir.write("up.toml", scene + "volume = \"up.vdb\"\n");
    auto pixels = [&](const char* name) {
        const std::string out = (dir / (std::string(name) + ".png")).string();
        EXPECT_EQ(volt("render " + (dir / (std::string(name) + ".toml")).string() + " -o " + out).code, 0);
        auto in = OIIO::ImageInput::open(out);
        std::vector<unsigned char> px(64 * 64 * in->spec().nchannels);
        in->read_image(0, 0, 0, -1, OIIO::TypeDesc::UINT8, px.data());
        return px;
    };
    const std::vector<unsigned char> a = pixels("plain"), b = pixels("up");
    ASSERT_EQ(a.size(), b.size());
    int off = 0, lit = 0;
    for (std::size_t i = 0; i < a.size(); ++i) off += std::abs(int(a[i]) - int(b[i])) > 2, lit += a[i] > 40;
    EXPECT_LE(off, int(a.size()) / 500) << "channels differing by more than 2";
    EXPECT_GT(lit, int(a.size()) / 10);  // the brain is in view
    EXPECT_NE(volt("info " + (dir / "up.vdb").string()).output.find("volt:up: z"), std::string::npos);
}

// A projection's transfer as a named color map: it renders, in the map's colors; a name that is
// not a map is one line naming the file, line and column.
TEST(Cli, ATransferFunctionMayBeANamedColorMap) {
    TempDir dir;
    ASSERT_EQ(volt("csg 'sphere(radius=8)' --voxel-size 0.5 -o " + (dir / "ball.vdb").string()).code, 0);
    const std::string scene = "[image]\nwidth = 24\nheight = 24\n[camera]\neye = [0, 0, -60]\nfov = 30\n"
                              "[[object]]\nvolume = \"ball.vdb\"\nmode = \"mip\"\n";
    dir.write("hot.toml", scene + "transfer = { map = \"hot\", range = [0, 1] }\n");
    const std::string image = (dir / "hot.png").string();
    ASSERT_EQ(volt("render " + (dir / "hot.toml").string() + " -o " + image).code, 0);
    auto in = OIIO::ImageInput::open(image);
    ASSERT_TRUE(in);
    std::vector<unsigned char> px(24 * 24 * in->spec().nchannels);
    ASSERT_TRUE(in->read_image(0, 0, 0, -1, OIIO::TypeDesc::UINT8, px.data()));
    const unsigned char* center = &px[(12 * 24 + 12) * in->spec().nchannels];
    EXPECT_GT(center[0], 240);  // the ball's maximum, 1: hot's white
    EXPECT_GT(center[2], 200);
    // A range in percentiles of the values is the range of the values volt info prints for them.
    const Result info = volt("info " + (dir / "ball.vdb").string());
    double p5 = 0, p95 = 0, skip = 0;
    ASSERT_EQ(std::sscanf(info.output.c_str() + info.output.find("1% "), "1%% %lf 5%% %lf 25%% %lf 50%% %lf 75%% %lf 95%% %lf",
                          &skip, &p5, &skip, &skip, &skip, &p95),
              6)
        << info.output;
    dir.write("pct.toml", scene + "transfer = { map = \"viridis\", range = [\"5%\", \"95%\"] }\n");
    dir.write("num.toml", scene + "transfer = { map = \"viridis\", range = [" + std::to_string(p5) + ", " +
                              std::to_string(p95) + "] }\n");
    auto read = [&](const char* name) {
        const std::string out = (dir / (std::string(name) + ".png")).string();
        EXPECT_EQ(volt("render " + (dir / (std::string(name) + ".toml")).string() + " -o " + out).code, 0) << name;
        auto image = OIIO::ImageInput::open(out);
        std::vector<unsigned char> bytes(24 * 24 * image->spec().nchannels);
        image->read_image(0, 0, 0, -1, OIIO::TypeDesc::UINT8, bytes.data());
        return bytes;
    };
    const std::vector<unsigned char> byPercent = read("pct"), byNumber = read("num");
    int worst = 0;
    for (std::size_t i = 0; i < byPercent.size(); ++i) worst = std::max(worst, std::abs(int(byPercent[i]) - int(byNumber[i])));
    EXPECT_LE(worst, 1);  // the same range, to the six digits volt info prints
    EXPECT_NE(byPercent, read("hot"));
    dir.write("bad.toml", scene + "transfer = { map = \"jet\" }\n");
    test::expectRefused("render " + (dir / "bad.toml").string() + " -o " + (dir / "bad.png").string(),
                        (dir / "bad.toml").string() +
                            ":10:20: transfer's map 'jet' is not a color map (grey, viridis, magma, bone, hot)",
                        dir / "bad.png");
}

TEST(Cli, SphereToImageEndToEnd) {
    TempDir dir;
    const Result csg = volt("csg 'sphere(radius=20)' --voxel-size 1 -o " + (dir / "sphere.vdb").string());
    ASSERT_EQ(csg.code, 0) << csg.output;
    const Result info = volt("info " + (dir / "sphere.vdb").string());
    EXPECT_NE(info.output.find("kind: sampled"), std::string::npos) << info.output;
    EXPECT_NE(info.output.find("kind: sampled (filter box, radius 3 voxels)"), std::string::npos)
        << info.output;
    EXPECT_NE(info.output.find(", 1]\n    value percentiles"), std::string::npos) << info.output;

    dir.write("scene.toml", R"([image]
width = 64
height = 48
[camera]
eye = [0, 0, -100]
look_at = [0, 0, 0]
fov = 30
[render]
background = [0, 0, 1]
[[light]]
position = [0, 0, -100]
[[object]]
volume = "sphere.vdb"
material = { color = [1, 0, 0] }
)");
    const Result render =
        volt("render " + (dir / "scene.toml").string() + " -o " + (dir / "out.png").string());
    ASSERT_EQ(render.code, 0) << render.output;
    EXPECT_EQ(render.output, "");  // quiet when not on a terminal

    auto in = OIIO::ImageInput::open((dir / "out.png").string());
    ASSERT_TRUE(in);
    const OIIO::ImageSpec& spec = in->spec();
    EXPECT_EQ(spec.width, 64);
    EXPECT_EQ(spec.height, 48);
    std::vector<unsigned char> px(size_t(spec.width) * spec.height * spec.nchannels);
    ASSERT_TRUE(in->read_image(0, 0, 0, -1, OIIO::TypeDesc::UINT8, px.data()));
    const unsigned char* center = &px[(size_t(24) * 64 + 32) * spec.nchannels];
    EXPECT_GT(center[0], 100);  // the red sphere
    EXPECT_EQ(center[2], 0);
    EXPECT_EQ(px[2], 255);  // the blue background in the corner
    EXPECT_EQ(px[0], 0);
}

TEST(Cli, RenderErrorNamesSceneLineAndWritesNoImage) {
    TempDir dir;
    dir.write("scene.toml",
              "[camera]\neye = [0, 0, -10]\nlok_at = [0, 0, 0]\n[[object]]\nvolume = \"x.vdb\"\n");
    const Result r = volt("render " + (dir / "scene.toml").string() + " -o " + (dir / "out.png").string());
    EXPECT_EQ(r.code, 1);
    EXPECT_EQ(lines(r.output), 1u) << r.output;
    EXPECT_NE(r.output.find("scene.toml:3:1: [camera] unknown key 'lok_at' (did you mean 'look_at'?)"),
              std::string::npos)
        << r.output;
    EXPECT_FALSE(std::filesystem::exists(dir / "out.png"));
    // A missing output folder is found before any work is done.
    const Result missing =
        volt("render " + (dir / "scene.toml").string() + " -o " + (dir / "no" / "out.png").string());
    EXPECT_EQ(missing.code, 1);
    EXPECT_NE(missing.output.find("directory '" + (dir / "no").string() + "' does not exist"),
              std::string::npos)
        << missing.output;
    const Result both = volt("voxelize x.obj --resolution 4 --voxel-size 1 -o x.vdb");
    EXPECT_EQ(both.code, 2);
    EXPECT_EQ(both.output.find("did you mean"), std::string::npos) << both.output;
}

// Each bad mesh: a one-line error naming the file, exit code 1, and no output file.
// A PLY header line other tools write without 'comment' (Blender's "Created by ...", as in
// assimp's Wuson.ply) is read past with one line saying so; the mesh is the same as without it.
TEST(Cli, PlyHeaderLinesThatAreNotPlyAreReadPastWithANotice) {
    TempDir dir;
    const std::string body = "element vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
                             "element face 4\nproperty list uchar int vertex_indices\nend_header\n"
                             "0 0 0\n10 0 0\n0 10 0\n0 0 10\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";
    const auto plain = dir.write("plain.ply", "ply\nformat ascii 1.0\n" + body);
    const auto stray = dir.write("stray.ply", "ply\nformat ascii 1.0\nCreated by a tool, source file: x\n"
                                              "Exported 2009\n" + body);
    const Result a = volt("voxelize " + plain.string() + " --voxel-size 0.5 -o " + (dir / "a.vdb").string());
    ASSERT_EQ(a.code, 0) << a.output;
    const Result b = volt("voxelize " + stray.string() + " --voxel-size 0.5 -o " + (dir / "b.vdb").string());
    ASSERT_EQ(b.code, 0) << b.output;
    EXPECT_EQ(b.output, "volt: " + stray.string() +
                            ":3:1: header line 'Created' is not PLY (nor 1 more); read past it as a comment\n")
        << b.output;
    auto report = [&](const char* name) {  // volt info past its first line, the file's name
        const std::string out = volt("info " + (dir / name).string()).output;
        return out.substr(out.find('\n'));
    };
    EXPECT_EQ(report("a.vdb"), report("b.vdb"));
    // Debian's copy of the file that prompted it.
    const std::filesystem::path wuson = "/usr/share/assimp/models/PLY/Wuson.ply";
    if (std::filesystem::exists(wuson)) {
        const Result w = volt("voxelize " + wuson.string() + " --resolution 32 -o " + (dir / "w.vdb").string());
        EXPECT_EQ(w.code, 0) << w.output;
        EXPECT_NE(w.output.find("Wuson.ply:3:1: header line 'Created' is not PLY"), std::string::npos) << w.output;
    }
}

TEST(Cli, VoxelizeBadInputs) {
    TempDir dir;
    struct Case {
        const char* name;
        std::string text;
        const char* message;
    };
    const std::vector<Case> cases = {
        {"empty.obj", "", ": the file is empty"},
        {"garbage.ply", "this is not a ply file\n",
         "garbage.ply:1:1: not a PLY file (it does not start with 'ply')"},
        {"nan.obj", "v 0 0 0\nv 1 0 nan\nv 0 1 0\nf 1 2 3\n", "nan.obj:2: 'nan' is not a finite number"},
        {"range.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n", "range.obj:4: face refers to vertex 9 of 3"},
        {"nobuffer.gltf",
         R"({"asset":{"version":"2.0"},"buffers":[{"uri":"missing.bin","byteLength":36}],"meshes":[]})",
         "missing.bin"},
        {"mesh.xyz", "1 2 3\n", "unknown mesh format '.xyz'"},
    };
    for (const Case& c : cases) {
        const auto in = dir.write(c.name, c.text);
        const Result r = volt("voxelize " + in.string() + " -o " + (dir / "out.vdb").string());
        EXPECT_EQ(r.code, 1) << c.name << ": " << r.output;
        EXPECT_EQ(lines(r.output), 1u) << r.output;
        EXPECT_EQ(r.output.rfind("volt: " + in.string(), 0), 0u) << r.output;
        EXPECT_NE(r.output.find(c.message), std::string::npos) << c.name << ": " << r.output;
        EXPECT_FALSE(std::filesystem::exists(dir / "out.vdb")) << c.name;
    }
}

TEST(Cli, VoxelizeRefusesAGridThatWouldNotFitBeforeAllocating) {
    TempDir dir;
    const auto in =
        dir.write("tri.obj", "v 0 0 0\nv 100 0 0\nv 0 100 0\nv 0 0 100\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n");
    const Result r =
        volt("voxelize " + in.string() + " --resolution 1000000 -o " + (dir / "out.vdb").string());
    EXPECT_EQ(r.code, 1) << r.output;
    EXPECT_NE(r.output.find("would need about"), std::string::npos) << r.output;
    EXPECT_EQ(lines(r.output), 1u) << r.output;
    EXPECT_FALSE(std::filesystem::exists(dir / "out.vdb"));
    const Result ok = volt("voxelize " + in.string() + " --resolution 32 -o " + (dir / "out.vdb").string());
    EXPECT_EQ(ok.code, 0) << ok.output;
}

// The shell options end to end: a quad is a sheet (the report says so with --verbose), --shell
// makes a closed tetrahedron hollow, and numbers that are not positive are refused in words.
TEST(Cli, VoxelizeShells) {
    TempDir dir;
    const auto quad = dir.write("quad.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n");
    const Result sheet =
        volt("voxelize " + quad.string() + " --resolution 32 --verbose -o " + (dir / "quad.vdb").string());
    EXPECT_EQ(sheet.code, 0) << sheet.output;
    EXPECT_NE(sheet.output.find("1 shells"), std::string::npos) << sheet.output;
    EXPECT_NE(sheet.output.find("(2.4 voxels), centered on the faces"), std::string::npos) << sheet.output;
    const auto tetra =
        dir.write("tetra.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n");
    const Result hollow = volt("voxelize " + tetra.string() + " --resolution 32 --shell 0.1 --verbose -o " +
                               (dir / "t.vdb").string());
    EXPECT_EQ(hollow.code, 0) << hollow.output;
    EXPECT_NE(hollow.output.find("1: 0 closed and apart"), std::string::npos)
        << hollow.output;  // not signed: a shell
    EXPECT_NE(hollow.output.find("1 shells"), std::string::npos) << hollow.output;
    const Result zero = volt("voxelize " + tetra.string() + " --shell 0 -o " + (dir / "z.vdb").string());
    EXPECT_EQ(zero.code, 2) << zero.output;
    EXPECT_EQ(zero.output, "volt: --shell: '0' is not a positive number; see 'volt voxelize --help'\n");
    EXPECT_FALSE(std::filesystem::exists(dir / "z.vdb"));
}

// OpenVDB's own tools open our files (Debian's libopenvdb-tools, installed with the rest).
TEST(Interop, VdbPrintReadsOurFiles) {
    TempDir dir;
    ASSERT_EQ(volt("csg 'sphere(radius=6)' -o " + (dir / "s.vdb").string()).code, 0);
    const Result info = volt("info " + (dir / "s.vdb").string());
    const Result print = test::shell("vdb_print -l " + (dir / "s.vdb").string());
    ASSERT_EQ(print.code, 0) << print.output;
    const std::string& out = print.output;
    EXPECT_NE(out.find("Name: density"), std::string::npos) << out;
    EXPECT_NE(out.find("class: fog volume"), std::string::npos) << out;
    EXPECT_NE(out.find("volt:kind: sampled"), std::string::npos) << out;
    // The active voxel count agrees with ours ("1,234" there, "1234" here).
    const size_t at = info.output.find("active voxels: ");
    ASSERT_NE(at, std::string::npos);
    std::string count = info.output.substr(at + 15, info.output.find('\n', at) - at - 15);
    std::string grouped;
    for (size_t i = 0; i < count.size(); ++i) {
        if (i > 0 && (count.size() - i) % 3 == 0) grouped += ',';
        grouped += count[i];
    }
    EXPECT_NE(out.find("Number of active voxels:       " + grouped), std::string::npos) << grouped << "\n"
                                                                                        << out;
}

}  // namespace
}  // namespace volt

namespace volt {
namespace {

// A big-endian uint16 raw array through `volt import` and back out through `volt info`; the
// layout errors are one line, exit 1 and leave no file.
// volt info gives where the surface is (a floor goes at its lowest y, not under the padding),
// the values' percentiles, and under --verbose their histogram.
TEST(Cli, InfoGivesTheSurfaceBoundsAndThePercentiles) {
    TempDir dir;
    const std::string ball = (dir / "ball.vdb").string();
    ASSERT_EQ(volt("csg 'translate([0, 3, 0], sphere(10))' --voxel-size 0.5 -o " + ball).code, 0);
    const Result info = volt("info " + ball);
    double lo[3], hi[3];
    const std::size_t at = info.output.find("surface at 0.5, world bounds: [");
    ASSERT_NE(at, std::string::npos) << info.output;
    ASSERT_EQ(std::sscanf(info.output.c_str() + at, "surface at 0.5, world bounds: [%lf, %lf, %lf] .. [%lf, %lf, %lf]",
                          &lo[0], &lo[1], &lo[2], &hi[0], &hi[1], &hi[2]),
              6)
        << info.output;
    for (int a = 0; a < 3; ++a) {  // the sampled ball's 0.5 surface is the sphere to a few hundredths
        const double center = a == 1 ? 3.0 : 0.0;
        EXPECT_NEAR(lo[a], center - 10.0, 0.05) << info.output;
        EXPECT_NEAR(hi[a], center + 10.0, 0.05) << info.output;
    }
    double padded = 0.0;  // the active voxels' box, padding and all, starts further out
    ASSERT_EQ(std::sscanf(info.output.c_str() + info.output.find("    world bounds: ["), "    world bounds: [%lf", &padded), 1);
    EXPECT_LT(padded, lo[0] - 0.5) << info.output;

    // 1000 values 0..999 as a raw scan: a scan has no surface unless asked; percentiles to a bin.
    std::string bytes;
    for (int n = 0; n < 1000; ++n) {
        const float v = float(n);
        bytes.append(reinterpret_cast<const char*>(&v), sizeof v);
    }
    const auto raw = dir.write("ramp.raw", bytes);
    const std::string ramp = (dir / "ramp.vdb").string();
    ASSERT_EQ(volt("import " + raw.string() + " --dims 10,10,10 --type float32 -o " + ramp).code, 0);
    const Result scan = volt("info " + ramp + " --verbose");
    EXPECT_EQ(scan.output.find("surface at"), std::string::npos) << scan.output;
    double p[7];
    const std::size_t pat = scan.output.find("value percentiles (active): 1% ");
    ASSERT_NE(pat, std::string::npos) << scan.output;
    ASSERT_EQ(std::sscanf(scan.output.c_str() + pat,
                          "value percentiles (active): 1%% %lf 5%% %lf 25%% %lf 50%% %lf 75%% %lf 95%% %lf 99%% %lf", &p[0],
                          &p[1], &p[2], &p[3], &p[4], &p[5], &p[6]),
              7)
        << scan.output;
    const double want[7] = {9.5, 49.5, 249.5, 499.5, 749.5, 949.5, 989.5};  // of 0 (not stored) .. 999
    for (int k = 0; k < 7; ++k) EXPECT_NEAR(p[k], want[k], 1.5) << k << "\n" << scan.output;
    const std::size_t histogram = scan.output.find("histogram (active values):\n");
    ASSERT_NE(histogram, std::string::npos) << scan.output;
    const std::size_t after = scan.output.find("    active voxels", histogram);
    EXPECT_EQ(std::count(scan.output.begin() + histogram, scan.output.begin() + after, '\n'), 33) << scan.output;
    const Result asked = volt("info " + ramp + " --isovalue 500");
    EXPECT_NE(asked.output.find("surface at 500, world bounds:"), std::string::npos) << asked.output;
}

TEST(Cli, ImportRawEndToEndAndLayoutErrors) {
    TempDir dir;
    std::string bytes;
    for (int n = 0; n < 4 * 3 * 2; ++n) bytes += {char(0), char(n + 1)};  // 1 .. 24, big-endian
    const auto raw = dir.write("a.raw", bytes);
    const std::string out = (dir / "a.vdb").string();
    const Result ok = volt("import " + raw.string() +
                           " --dims 4x3x2 --type uint16 --big-endian --spacing 0.5,0.5,2 -o " + out);
    ASSERT_EQ(ok.code, 0) << ok.output;
    const Result info = volt("info " + out);
    EXPECT_NE(info.output.find("dimensions: 4 x 3 x 2"), std::string::npos) << info.output;
    EXPECT_NE(info.output.find("voxel size: [0.5, 0.5, 2]"), std::string::npos) << info.output;
    EXPECT_NE(info.output.find("value range (active): [1, 24]"), std::string::npos) << info.output;

    const std::string bad = (dir / "b.vdb").string();
    const Result noDims = volt("import " + raw.string() + " --type uint16 -o " + bad);
    EXPECT_EQ(noDims.code, 1);
    EXPECT_EQ(noDims.output,
              "volt: --type, --big-endian and --header-bytes describe a raw array: give --dims too\n");
    const Result shortFile = volt("import " + raw.string() + " --dims 4,3,3 --type uint16 -o " + bad);
    EXPECT_EQ(shortFile.code, 1);
    EXPECT_EQ(lines(shortFile.output), 1u);
    EXPECT_EQ(shortFile.output.rfind("volt: " + raw.string() + ": truncated", 0), 0u) << shortFile.output;
    const Result noLayout = volt("import " + raw.string() + " -o " + bad);
    EXPECT_EQ(noLayout.code, 1);
    EXPECT_NE(noLayout.output.find("a raw array needs its layout"), std::string::npos) << noLayout.output;
    EXPECT_FALSE(std::filesystem::exists(bad));
}

}  // namespace
}  // namespace volt
