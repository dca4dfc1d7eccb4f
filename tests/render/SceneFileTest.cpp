#include "SceneFixture.h"
#include "render/Scene.h"
#include "render/SceneError.h"

#include <gtest/gtest.h>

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

TEST(SceneFile, ShapeErrorsNameTheirLine) {
    test::SphereScene s;
    const auto two = s.scene(kCamera + "[[object]]\nshape = \"polygon\"\nvertices = [[0, 0, 0], [1, 0, 0]]\n");
    EXPECT_EQ(errorOf(two), two.string() + ":4:1: [[object]] a polygon needs 'vertices', at least 3 of them");
    const auto typo = s.scene(kCamera + "[[object]]\nshape = \"sphear\"\n");
    EXPECT_EQ(errorOf(typo), typo.string() + ":5:9: [[object]] 'shape' must be one of 'sphere', 'plane', 'polygon', "
                                             "'box', 'mesh', not 'sphear' (did you mean 'sphere'?)");
    const auto mesh = s.scene(kCamera + "[[object]]\nshape = \"mesh\"\nmesh = \"part.obj\"\n");
    EXPECT_EQ(errorOf(mesh), mesh.string() + ":6:8: [[object]] mesh file '" + (s.dir() / "part.obj").string() +
                                 "' does not exist");
    const auto both = s.scene(kCamera + "[[object]]\nshape = \"sphere\"\nvolume = \"sphere.vdb\"\n");
    EXPECT_EQ(errorOf(both), both.string() +
                                 ":4:1: [[object]] needs either 'shape' (sphere, plane, polygon, box, mesh) or 'volume' (a .vdb file)");
    const auto collinear = s.scene(kCamera + "[[object]]\nshape = \"polygon\"\nvertices = [[0, 0, 0], [1, 0, 0], [2, 0, 0]]\n");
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
    EXPECT_EQ(errorOf(shading), shading.string() + ":7:11: [[object]] 'shading' and 'step' are for mode = \"composite\"");
    const auto order = s.scene(object + "mode = \"mip\"\ntransfer = [[1, 0, 0, 0, 0], [0.5, 1, 1, 1, 1]]\n");
    EXPECT_NE(errorOf(order).find(":7:12: [[object]] transfer function values must increase"), std::string::npos)
        << errorOf(order);
    const auto shape = s.scene(object + "mode = \"composite\"\ntransfer = [[1, 0, 0, 0]]\n");
    EXPECT_EQ(errorOf(shape), shape.string() + ":7:13: [[object]] each transfer point is [value, r, g, b, alpha]");
    s.dir().write("tf.txt", "# value r g b alpha\n0 0 0 0 0\n1 1 1 1\n");
    const auto file = s.scene(object + "mode = \"composite\"\ntransfer = \"tf.txt\"\n");
    EXPECT_NE(errorOf(file).find("tf.txt:3: expected 'value r g b alpha'"), std::string::npos) << errorOf(file);
    s.dir().write("good.txt", "0 0 0 0 0\n1 1 1 1 0.5  # opaque-ish white\n");
    EXPECT_EQ(errorOf(s.scene(object + "mode = \"composite\"\ntransfer = \"good.txt\"\nshading = \"gradient\"\n")), "");
}

}  // namespace
}  // namespace volt
