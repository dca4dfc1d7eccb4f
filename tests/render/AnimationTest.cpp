// Animated scene files (render/SceneDocument.h): each frame's values from the keys, camera paths
// that follow the eye, overrides from the command line, their errors, volumes shared by frames,
// and a camera that frames what is visible.
#include "SceneFixture.h"
#include "render/SceneBuild.h"
#include "render/SceneFile.h"
#include "render/Keyframes.h"
#include "render/Renderer.h"
#include "render/Scene.h"
#include "render/SceneDocument.h"
#include "render/SceneError.h"
#include "render/SceneKinds.h"

#include <gtest/gtest.h>

#include <cmath>

namespace volt {
namespace {

const std::string kObject = "[[object]]\nname = \"ball\"\nvolume = \"sphere.vdb\"\n";

std::string errorOf(const std::filesystem::path& p, const std::vector<std::string>& sets = {},
                    int frame = 0) {
    try {
        SceneDocument(p, sets).frame(frame);
    } catch (const SceneError& e) {
        return e.what();
    }
    return "";
}

TEST(Animation, FramesTakeTheirValuesFromTheKeys) {
    test::SphereScene s;
    const auto p = s.scene(R"([animation]
frames = 11
[image]
width = { keys = [[0, 100], [10, 200]], interpolation = "linear" }
[camera]
eye = { keys = [[0, [0, 0, -100]], [10, [100, 0, -100]]], interpolation = "linear" }
look_at = [0, 0, 0]
fov = { keys = [[0, 20], [5, 60], [10, 20]] }
[[object]]
volume = "sphere.vdb"
mode = "isosurface"
isovalue = { keys = [[0, 0.25], [10, 0.75]], interpolation = "linear" }
interpolation = { keys = [[0, "nearest"], [4, "trilinear"]] }
)");
    SceneDocument doc(p);
    EXPECT_EQ(doc.frames(), 11);
    EXPECT_TRUE(doc.animated());
    for (int f = 0; f < 11; ++f) {
        const SceneDesc d = doc.frame(f);
        EXPECT_EQ(d.image.width, 100 + 10 * f);  // integers stay integers
        EXPECT_NEAR((d.camera.eye - Vec3(10.0 * f, 0, -100)).length(), 0.0, 1e-12) << f;
        EXPECT_EQ(d.objects[0].interpolation, f < 4 ? Interpolation::Nearest : Interpolation::Trilinear) << f;
    }
    EXPECT_DOUBLE_EQ(doc.frame(5).camera.fovDegrees, 60.0);  // through its keys
    EXPECT_DOUBLE_EQ(doc.frame(0).camera.fovDegrees, 20.0);
}

TEST(Animation, FollowLooksAlongThePath) {
    test::SphereScene s;
    // A quarter circle of radius 100 from -z to +x, keyed every 10 degrees (smooth).
    std::string keys;
    for (int k = 0; k <= 9; ++k) {
        const double a = k * M_PI / 18;
        keys += (k ? ", " : "") + std::string("[") + std::to_string(k * 10) + ", [" +
                std::to_string(100 * std::sin(a)) + ", 0, " + std::to_string(-100 * std::cos(a)) + "]]";
    }
    const auto p = s.scene("[animation]\nframes = 91\n[camera]\neye = { keys = [" + keys +
                           "] }\nfollow = true\n" + kObject);
    SceneDocument doc(p);
    for (int f : {10, 45, 80}) {
        const SceneDesc d = doc.frame(f);
        const Vec3 view = (d.camera.lookAt - d.camera.eye).unit(), radial = d.camera.eye.unit();
        EXPECT_NEAR(view.dot(radial), 0.0, 2e-3) << f;                    // tangent to the circle
        EXPECT_GT(view[0] * -radial[2] + view[2] * radial[0], 0.0) << f;  // forward along it
    }
    EXPECT_EQ(errorOf(s.scene("[camera]\neye = [0, 0, -100]\nfollow = true\n" + kObject)),
              p.string() + ":3:10: [camera] 'follow' looks along the eye's path: animate 'eye' with keys");
}

// [camera] orbit: the eye on the circle of its closed form at every frame, looking at the
// center, a whole turn a loop (frame `frames` would be frame 0); kept by text(); set apart by
// an eye of its own.
TEST(Animation, AnOrbitPutsTheEyeOnItsCircle) {
    test::SphereScene s;
    const auto p = s.scene("[animation]\nframes = 8\n[camera]\norbit = { center = [5, 1, 2], radius = 50, height = 20, "
                           "degrees = 360 }\n" + kObject);
    SceneDocument doc(p);
    for (int f = 0; f < 8; ++f) {
        const SceneDesc d = doc.frame(f);
        const double a = 2 * M_PI * f / 8;
        EXPECT_NEAR((d.camera.eye - Vec3(5 + 50 * std::sin(a), 21, 2 - 50 * std::cos(a))).length(), 0.0, 1e-9) << f;
        EXPECT_NEAR((d.camera.lookAt - Vec3(5, 1, 2)).length(), 0.0, 1e-12) << f;
    }
    // Written back as the orbit, it reads back the same.
    const std::string text = doc.text();
    EXPECT_NE(text.find("orbit"), std::string::npos) << text;
    SceneDocument again(p, text, {});
    EXPECT_NEAR((again.frame(3).camera.eye - doc.frame(3).camera.eye).length(), 0.0, 1e-9);
    const auto both = s.scene("[camera]\neye = [0, 0, -100]\norbit = { radius = 10 }\n" + kObject);
    EXPECT_EQ(errorOf(both), both.string() + ":2:7: [camera] 'eye' and 'orbit' both place the eye; give one");
}

// A cyclic track closes its loop: at the last key it goes on to the first, reached a period on,
// with one tangent across the seam; six keys on a circle stay within Catmull-Rom's 2.6% of it.
TEST(Animation, CyclicKeysCloseTheLoop) {
    std::vector<double> frames;
    std::vector<std::vector<double>> values;
    for (int k = 0; k < 6; ++k) {
        const double a = k * M_PI / 3;
        frames.push_back(10.0 * k), values.push_back({std::cos(a), std::sin(a)});
    }
    const Track loop(frames, values, Track::Interpolation::Smooth, 60.0);
    for (const double f : {0.0, 10.0, 50.0}) EXPECT_NEAR(loop.at(f)[0], values[std::size_t(f / 10)][0], 1e-12);
    // Across the seam, from 59.999 to 60 (= 0) to 0.001: continuous, and so is its derivative.
    const auto before = loop.at(59.999), after = loop.at(0.001), d0 = loop.derivative(59.999), d1 = loop.derivative(0.001);
    for (int c = 0; c < 2; ++c) {
        EXPECT_NEAR(before[c], after[c], 1e-3) << c;
        EXPECT_NEAR(d0[c], d1[c], 1e-4) << c;
    }
    EXPECT_NEAR(loop.at(60.0)[0], 1.0, 1e-12);
    EXPECT_NEAR(loop.at(65.0)[1], loop.at(5.0)[1], 1e-12);
    double worst = 0.0;
    for (double f = 0.0; f < 60.0; f += 0.5) {
        const auto v = loop.at(f);
        worst = std::max(worst, std::abs(std::hypot(v[0], v[1]) - 1.0));
    }
    EXPECT_LT(worst, 0.03);
    EXPECT_GT(worst, 0.01);  // a cubic through six points is not the circle: an orbit is
    // Through a scene file: interpolation = "cyclic".
    test::SphereScene s;
    const auto p = s.scene("[animation]\nframes = 40\n[camera]\neye = [0, 0, -100]\nfov = { keys = [[0, 20], [20, 60]], "
                           "interpolation = \"cyclic\" }\n" + kObject);
    SceneDocument doc(p);
    EXPECT_NEAR(doc.frame(39).camera.fovDegrees, doc.frame(1).camera.fovDegrees, 1e-9);  // symmetric about 0
    EXPECT_NE(doc.text().find("cyclic"), std::string::npos);
}

TEST(Animation, BadKeysAreErrorsWithTheirPlace) {
    test::SphereScene s;
    const std::string cam = "[camera]\neye = [0, 0, -100]\n";
    auto p = s.scene(cam + "fov = { keys = [[0, 20], [5, 30]] }\n" + kObject);
    EXPECT_EQ(errorOf(p),
              p.string() +
                  ":3:7: 'camera.fov' 'keys' animate a value: the file needs an [animation] table "
                  "with 'frames'");
    p = s.scene("[animation]\nframes = 5\n" + cam + "fov = { keys = [[0, 20], [5, 30]] }\n" + kObject);
    EXPECT_EQ(errorOf(p),
              p.string() + ":5:27: 'camera.fov' frame 5.000000 is not in the animation's frames (0 to 4)");
    p = s.scene("[animation]\nframes = 5\n" + cam + "fov = { keys = [[3, 20], [1, 30]] }\n" + kObject);
    EXPECT_EQ(errorOf(p), p.string() + ":5:27: 'camera.fov' key frames must increase");
    p = s.scene("[animation]\nframes = 5\n" + cam + "up = { keys = [[0, [0, 1, 0]], [4, [0, 1]]] }\n" +
                kObject);
    EXPECT_EQ(errorOf(p),
              p.string() + ":5:36: 'camera.up' every key's value must have the first key's type and shape");
    p = s.scene("[animation]\nframes = 5\n" + cam + "fov = { keys = [[0, 20]], smooth = true }\n" + kObject);
    EXPECT_EQ(errorOf(p).rfind(p.string() + ":5:27: 'camera.fov' unknown key 'smooth'", 0), 0u) << errorOf(p);
    // A value out of range at one frame names the frame.
    p = s.scene("[animation]\nframes = 5\n" + cam + "fov = { keys = [[0, 100], [4, 220]] }\n" + kObject);
    EXPECT_EQ(errorOf(p, {}, 3),
              p.string() + ":3:1: [camera] fov must be between 0 and 180 degrees (frame 3)");
    EXPECT_EQ(errorOf(p, {}, 5), p.string() + ": there is no frame 5 (frames 0 to 4)");
}

TEST(Animation, OverridesSetAnyKeyAndAreCheckedLikeTheFile) {
    test::SphereScene s;
    const auto p = s.scene("[camera]\neye = [0, 0, -100]\n" + kObject + kObject);
    SceneDocument doc(p, {"camera.fov=25", "image.width=64", "object.2.isovalue=0.3",
                          "object.ball.visible=false", "render.background=[0.5, 0.5, 0.5]"});
    const SceneDesc d = doc.frame(0);
    EXPECT_EQ(d.camera.fovDegrees, 25.0);
    EXPECT_EQ(d.image.width, 64);
    EXPECT_FALSE(d.objects[0].effects.visible);  // the first named ball
    EXPECT_EQ(d.render.background, Vec3(0.5));
    EXPECT_EQ(errorOf(p, {"camera.fov=wide"}), "--set camera.fov=wide: [camera] 'fov' must be a number");
    EXPECT_EQ(errorOf(p, {"camera.fovv=20"}),
              "--set camera.fovv=20: [camera] unknown key 'fovv' (did you mean 'fov'?)");
    EXPECT_EQ(errorOf(p, {"object.3.isovalue=1"}),
              "--set object.3.isovalue=1: no [[object]] '3'; pick one by its number (1 to 2) or its name");
    EXPECT_EQ(errorOf(p, {"camera"}),
              "--set camera: write --set KEY=VALUE, KEY a dotted path (camera.fov, object.2.isovalue)");
    EXPECT_EQ(errorOf(p, {"camera.eye.x=1"}), "--set camera.eye.x=1: 'eye' is not a table");
    // A value out of its range is blamed on the --set that gave it, not on the file's table.
    EXPECT_EQ(errorOf(p, {"camera.fov=500"}),
              "--set camera.fov=500: [camera] fov must be between 0 and 180 degrees");
    EXPECT_EQ(errorOf(p, {"image.width=0"}),
              "--set image.width=0: [image] width and height must be between 1 and 65536");
}

TEST(Animation, FramesShareTheirVolumes) {
    test::SphereScene s;
    const auto p = s.scene(
        "[animation]\nframes = 3\n[camera]\neye = { keys = [[0, [0, 0, -100]], [2, [100, 0, 0]]] }\n" +
        kObject);
    SceneDocument doc(p);
    VolumeCache cache;
    const Image first = render(buildScene(doc.frame(1), &cache));
    // Another volume under the same name: the frames that share the cache still see the first.
    writeVolume(csg::buildVolume(lang::inlineSource("sphere(radius=10)")), s.dir() / "sphere.vdb");
    EXPECT_EQ(render(buildScene(doc.frame(1), &cache)).rgb, first.rgb);
    EXPECT_NE(render(buildScene(doc.frame(1))).rgb, first.rgb);
}

TEST(Animation, FitFramesTheVisibleObjects) {
    // A sphere of radius 20 (bounds: a cube of side 40 and more, the sampled voxels' box) seen
    // with fov 30: its bounding sphere, less the default margin of 5%, fills the view's height,
    // so the sphere's disk has radius tan(asin(r / D)) / tan(15 degrees) of half the image, with
    // D = R / 0.95 / sin(15 degrees).
    test::SphereScene s;
    const auto p = s.scene(
        "[image]\nwidth = 201\nheight = 201\n[camera]\neye = [0, 0, -1]\nfov = 30\nfit = true\n"
        "[render]\nambient = 1\n" +
        kObject + "material = { color = 1, diffuse = 0, ambient = 1 }\n");
    const SceneDesc d = loadSceneDesc(p);
    const Scene scene = buildScene(d);
    const Image image = render(scene);
    int rows = 0;
    for (int y = 0; y < 201; ++y) rows += image.rgb[(y * 201 + 100) * 3] > 0.5f;
    const openvdb::BBoxd b = scene.projectionBounds.empty() ? scene.bounds[0] : scene.projectionBounds[0];
    const double R = 0.5 * b.extents().length() / 0.95, D = R / std::sin(M_PI / 12);
    const double want = 201.0 * std::tan(std::asin(20.0 / D)) / std::tan(M_PI / 12);
    EXPECT_NEAR(rows, want, 3.0) << "bounds half-diagonal " << R;
}

}  // namespace
}  // namespace volt
