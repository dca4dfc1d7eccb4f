#include "SceneFixture.h"
#include "render/SceneBuild.h"
#include "render/SceneFile.h"
#include "render/Scene.h"
#include "render/SceneError.h"
#include "render/SceneKinds.h"

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <map>

namespace volt {
namespace {

std::string errorOf(const std::filesystem::path& p) {
    try {
        buildScene(loadSceneDesc(p));
    } catch (const SceneError& e) {
        return e.what();
    }
    return "";
}

const std::string kCamera = "[camera]\neye = [0, 0, -100]\nlook_at = [0, 0, 0]\n";

TEST(SceneFile, TheSmallestFileParses) {
    test::SphereScene s;
    const SceneDesc d = loadSceneDesc(s.scene(kCamera + "[[object]]\nvolume = \"sphere.vdb\"\n"));
    EXPECT_EQ(d.image.width, 500);
    ASSERT_EQ(d.objects.size(), 1u);
    EXPECT_EQ(d.objects[0].volumePath, s.dir() / "sphere.vdb");  // relative to the scene file
}

TEST(SceneFile, UnknownKeyNamesLineAndSuggests) {
    test::SphereScene s;
    const auto p = s.scene("[camera]\neye = [0, 0, -100]\nfvo = 30\n[[object]]\nvolume = \"sphere.vdb\"\n");
    EXPECT_EQ(errorOf(p), p.string() + ":3:1: [camera] unknown key 'fvo' (did you mean 'fov'?)");
}

TEST(SceneFile, WrongTypeNamesLine) {
    test::SphereScene s;
    const auto p = s.scene(kCamera + "[[object]]\nvolume = \"sphere.vdb\"\nisovalue = \"half\"\n");
    EXPECT_EQ(errorOf(p), p.string() + ":6:12: [[object]] 'isovalue' must be a number");
    const auto q = s.scene(kCamera + "[[object]]\nvolume = \"sphere.vdb\"\nmaterial = { color = [1, 2] }\n");
    EXPECT_EQ(errorOf(q), q.string() + ":6:22: material 'color' must be an array of 3 numbers");
}

TEST(SceneFile, MissingVolumeFileNamesLine) {
    test::SphereScene s;
    const auto p = s.scene(kCamera + "[[object]]\nvolume = \"bolt.vdb\"\n");
    EXPECT_EQ(errorOf(p), p.string() + ":5:10: [[object]] volume file '" + (s.dir() / "bolt.vdb").string() +
                              "' does not exist");
}

TEST(SceneFile, UnreadableVolumeNamesTheObjectAndTheFile) {
    test::SphereScene s;
    s.dir().write("junk.vdb", "not a volume");
    const auto p = s.scene(kCamera + "\n[[object]]\nvolume = \"junk.vdb\"\n");
    EXPECT_EQ(errorOf(p), p.string() + ":5:1: " + (s.dir() / "junk.vdb").string() + ": not a VDB file");
}

TEST(SceneFile, SyntaxErrorsAndMissingTables) {
    test::SphereScene s;
    const auto p = s.scene("[camera\n");
    EXPECT_EQ(errorOf(p).rfind(p.string() + ":1:", 0), 0u) << errorOf(p);
    const auto q = s.scene("[[object]]\nvolume = \"sphere.vdb\"\n");
    EXPECT_NE(errorOf(q).find("needs a [camera] table"), std::string::npos) << errorOf(q);
    const auto r = s.scene(kCamera + "fov = 30\nheight = 3\n[[object]]\nvolume = \"sphere.vdb\"\n");
    EXPECT_NE(errorOf(r).find("'height' is for orthographic cameras"), std::string::npos) << errorOf(r);
    const auto t = s.scene(kCamera + "[[object]]\nvolume = \"sphere.vdb\"\nmode = \"isosurfce\"\n");
    EXPECT_NE(errorOf(t).find("(did you mean 'isosurface'?)"), std::string::npos) << errorOf(t);
}

}  // namespace
}  // namespace volt

namespace volt {
namespace {

TEST(SceneFile, NegativeColorsAndCoefficientsAreRefusedWhereTheyStand) {
    // A negative ambient is refused: it once meant "the same as diffuse".
    test::SphereScene s;
    const std::string sphere = kCamera + "[[object]]\nshape = \"sphere\"\n";
    const auto ambient = s.scene(sphere + "material = { diffuse = 0.5, ambient = -1 }\n");
    EXPECT_EQ(errorOf(ambient), ambient.string() + ":6:39: material 'ambient' must not be negative");
    const auto color = s.scene(sphere + "material = { color = [1, -0.5, 0] }\n");
    EXPECT_EQ(errorOf(color), color.string() + ":6:22: material 'color' must not be negative");
    const auto light = s.scene(sphere + "[[light]]\nintensity = -2\n");
    EXPECT_EQ(errorOf(light), light.string() + ":7:13: [[light]] 'intensity' must not be negative");
    const auto background = s.scene(sphere + "[render]\nbackground = -1\n");
    EXPECT_EQ(errorOf(background), background.string() + ":7:14: [render] 'background' must not be negative");
}

TEST(SceneFile, ShapeErrorsNameTheirLine) {
    test::SphereScene s;
    const auto two =
        s.scene(kCamera + "[[object]]\nshape = \"polygon\"\nvertices = [[0, 0, 0], [1, 0, 0]]\n");
    EXPECT_EQ(errorOf(two), two.string() + ":4:1: [[object]] a polygon needs 'vertices', at least 3 of them");
    const auto typo = s.scene(kCamera + "[[object]]\nshape = \"sphear\"\n");
    EXPECT_EQ(errorOf(typo), typo.string() +
                                 ":5:9: [[object]] 'shape' must be one of 'sphere', 'plane', 'polygon', "
                                 "'box', 'mesh', not 'sphear' (did you mean 'sphere'?)");
    const auto mesh = s.scene(kCamera + "[[object]]\nshape = \"mesh\"\nmesh = \"part.obj\"\n");
    EXPECT_EQ(errorOf(mesh), mesh.string() + ":6:8: [[object]] mesh file '" +
                                 (s.dir() / "part.obj").string() + "' does not exist");
    const auto both = s.scene(kCamera + "[[object]]\nshape = \"sphere\"\nvolume = \"sphere.vdb\"\n");
    EXPECT_EQ(errorOf(both), both.string() +
                                 ":4:1: [[object]] needs either 'shape' (sphere, plane, polygon, box, mesh) "
                                 "or 'volume' (a .vdb file)");
    const auto collinear =
        s.scene(kCamera + "[[object]]\nshape = \"polygon\"\nvertices = [[0, 0, 0], [1, 0, 0], [2, 0, 0]]\n");
    EXPECT_EQ(errorOf(collinear), collinear.string() + ":4:1: the polygon's vertices are collinear");
}

}  // namespace
}  // namespace volt

namespace volt {
namespace {

TEST(SceneFile, ProjectionKeysAndTransferFunctionErrors) {
    test::SphereScene s;
    const std::string object = kCamera + "[[object]]\nvolume = \"sphere.vdb\"\n";
    const auto iso = s.scene(object + "mode = \"mip\"\nisovalue = 0.3\n");
    EXPECT_EQ(errorOf(iso), iso.string() + ":7:12: [[object]] 'isovalue' is for mode = \"isosurface\"");
    const auto shading = s.scene(object + "mode = \"mip\"\nshading = \"gradient\"\n");
    EXPECT_EQ(errorOf(shading), shading.string() + ":7:11: [[object]] 'shading' is for mode = \"composite\"");
    const auto order = s.scene(object + "mode = \"mip\"\ntransfer = [[1, 0, 0, 0, 0], [0.5, 1, 1, 1, 1]]\n");
    EXPECT_NE(errorOf(order).find(":7:12: [[object]] transfer function values must increase"),
              std::string::npos)
        << errorOf(order);
    const auto shape = s.scene(object + "mode = \"composite\"\ntransfer = [[1, 0, 0, 0]]\n");
    EXPECT_EQ(errorOf(shape),
              shape.string() + ":7:13: [[object]] each transfer point is [value, r, g, b, alpha]");
    s.dir().write("tf.txt", "# value r g b alpha\n0 0 0 0 0\n1 1 1 1\n");
    const auto file = s.scene(object + "mode = \"composite\"\ntransfer = \"tf.txt\"\n");
    EXPECT_NE(errorOf(file).find("tf.txt:3:8: the line ends where an alpha should be"), std::string::npos)
        << errorOf(file);
    // Every word of a line is a number in its domain, where it stands: a word is not a comment.
    const std::pair<const char*, const char*> bad[] = {
        {"0 0 0 0 0\n0.5 zero 1 1 0.5\n", "tf.txt:2:5: 'zero' is not a number (a red)"},
        {"abc 0 0 0 0\n", "tf.txt:1:1: 'abc' is not a number (a value)"},
        {"0 0 0 0 0\n1 1 1 1 1.5\n", "tf.txt:2:9: alpha 1.5 is not in [0, 1]"},
        {"0 0 -0.5 0 0\n", "tf.txt:1:5: a color component must not be negative"},
        {"0 0 0 0 0 7\n", "tf.txt:1:11: expected 'value r g b alpha', found more on the line"},
        {"1 0 0 0 0\n1 1 1 1 1\n", "tf.txt:2:1: values must increase (1 then 1)"},
    };
    for (const auto& [text, message] : bad) {
        s.dir().write("tf.txt", text);
        EXPECT_NE(errorOf(file).find(message), std::string::npos) << errorOf(file);
    }
    s.dir().write("good.txt", "0 0 0 0 0\n1 1 1 1 0.5  # opaque-ish white\n");
    EXPECT_EQ(
        errorOf(s.scene(object + "mode = \"composite\"\ntransfer = \"good.txt\"\nshading = \"gradient\"\n")),
        "");
}

}  // namespace
}  // namespace volt

namespace volt {
namespace {

// The registry of kinds (render/SceneKinds.h): a key another kind takes names that kind, and
// every kind registered makes its object from its defaults.
TEST(SceneFile, AnotherKindsKeyNamesTheKindsThatTakeIt) {
    test::SphereScene s;
    const auto radius = s.scene(kCamera + "[[object]]\nshape = \"box\"\nradius = 2\n");
    EXPECT_EQ(errorOf(radius), radius.string() + ":6:10: [[object]] 'radius' is for shape = \"sphere\"");
    const auto transfer = s.scene(
        kCamera + "[[object]]\nvolume = \"sphere.vdb\"\ntransfer = [[0, 0, 0, 0, 0], [1, 1, 1, 1, 1]]\n");
    EXPECT_EQ(
        errorOf(transfer),
        transfer.string() +
            ":6:12: [[object]] 'transfer' is for mode = \"mip\", \"minip\", \"average\" or \"composite\"");
    const auto light =
        s.scene(kCamera + "[[light]]\ndirection = [0, -1, 0]\n[[object]]\nvolume = \"sphere.vdb\"\n");
    EXPECT_EQ(errorOf(light), light.string() + ":5:13: [[light]] 'direction' is for type = \"directional\"");
    const auto unknown = s.scene(kCamera + "[[object]]\nshape = \"sphere\"\nradios = 2\n");
    EXPECT_EQ(errorOf(unknown),
              unknown.string() + ":6:1: [[object]] unknown key 'radios' (did you mean 'radius'?)");
}

TEST(SceneFile, EveryRegisteredKindMakesItsObject) {
    test::SphereScene s;
    s.dir().write("tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    const std::map<std::string, std::string> keys{
        {"polygon", "vertices = [[0, 0, 0], [1, 0, 0], [0, 1, 0]]\n"}, {"mesh", "mesh = \"tri.obj\"\n"}};
    for (const ObjectKind& k : shapeKinds()) {
        const auto it = keys.find(k.name);
        const Scene scene = buildScene(loadSceneDesc(s.scene(kCamera + "[[object]]\nshape = \"" + k.name +
                                                             "\"\n" + (it == keys.end() ? "" : it->second))));
        EXPECT_EQ(scene.objects.size(), 1u) << k.name;
    }
    for (const ObjectKind& k : volumeModes()) {
        const Scene scene = buildScene(loadSceneDesc(
            s.scene(kCamera + "[[object]]\nvolume = \"sphere.vdb\"\nmode = \"" + k.name + "\"\n")));
        EXPECT_EQ(scene.objects.size() + scene.projections.size(), 1u) << k.name;
        EXPECT_EQ(scene.projections.size(), std::string(k.name) == "isosurface" ? 0u : 1u) << k.name;
    }
    for (const LightKind& k : lightKinds()) {
        const Scene scene = buildScene(loadSceneDesc(s.scene(kCamera + "[[light]]\ntype = \"" + k.name +
                                                             "\"\n[[object]]\nvolume = \"sphere.vdb\"\n")));
        ASSERT_EQ(scene.lights.size(), 1u) << k.name;
        EXPECT_EQ(scene.lights[0].type == Light::Type::Directional, std::string(k.name) == "directional");
    }
}

}  // namespace
}  // namespace volt

namespace volt {
namespace {

// The kinds' tables (render/SceneKinds.cpp, render/kinds/LightKinds.cpp) read the files; the
// reference (docs/scene-format.md) must name every kind of each and every key it takes.
TEST(SceneFile, TheReferenceNamesEveryKindOfTheTablesAndItsKeys) {
    std::ifstream in(std::string(VOLT_SOURCE_DIR) + "/docs/scene-format.md");
    const std::string doc((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    ASSERT_FALSE(doc.empty());
    int kinds = 0;
    auto check = [&](const KindName& k) {
        ++kinds;
        EXPECT_NE(doc.find("\"" + std::string(k.name) + "\""), std::string::npos) << k.name;
        for (const std::string& key : k.keys) EXPECT_NE(doc.find("`" + key + "`"), std::string::npos) << k.name << " " << key;
    };
    for (const ObjectKind& k : shapeKinds()) check(k);
    for (const ObjectKind& k : volumeModes()) check(k);
    for (const LightKind& k : lightKinds()) check(k);
    EXPECT_GE(kinds, 12);
}

}  // namespace
}  // namespace volt
