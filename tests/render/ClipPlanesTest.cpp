// Cut planes against a direct point-in-region test, a cut sphere's silhouette against the area
// of the half disk that remains, and its cut face (the cap) against the disk it must be.

#include "SceneFixture.h"
#include "render/SceneBuild.h"
#include "render/SceneFile.h"
#include "render/ClipPlanes.h"
#include "render/Renderer.h"
#include "render/Scene.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace volt {
namespace {

TEST(ClipPlanes, KeptSpansAreExactlyThePointsOffTheCutSideOfSomePlane) {
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    auto vec = [&] { return Vec3(u(rng), u(rng), u(rng)); };
    int wrong = 0;
    for (int trial = 0; trial < 2000; ++trial) {
        ClipPlanes clip;
        for (int n = 0; n < 1 + trial % 3; ++n) clip.planes.push_back({vec() * 0.5, vec()});
        const Ray ray{vec() * 2.0, vec().unitSafe()};
        const Spans kept = clip.kept(ray, 0.0, 4.0);
        for (int k = 0; k < 50; ++k) {
            const double t = 4.0 * (k + 0.5) / 50;
            bool removed = true;
            for (const ClipPlane& p : clip.planes)
                removed = removed && (ray.at(t) - p.point).dot(p.normal) > 0.0;
            bool inSpan = false;
            for (int i = 0; i < kept.count; ++i) inSpan = inSpan || (t >= kept.t[i][0] && t <= kept.t[i][1]);
            wrong += inSpan == removed;
        }
    }
    EXPECT_EQ(wrong, 0);
}

TEST(ClipPlanes, ACutSphereShowsAHalfDisk) {
    test::SphereScene s;
    const std::string scene = R"(
[image]
width = 200
height = 200
[camera]
type = "orthographic"
eye = [0, 0, -100]
look_at = [0, 0, 0]
height = 50
[[light]]
position = [0, 0, -100]
[[object]]
volume = "sphere.vdb"
)";
    auto covered = [&](const std::string& extra) {
        const Image image = render(buildScene(loadSceneDesc(s.scene(scene + extra))));
        double pixels = 0.0;
        for (float a : image.alpha) pixels += a;
        return pixels * (50.0 / 200) * (50.0 / 200);  // world area
    };
    const double whole = covered(""), half = covered("clip = [{ point = [0, 0, 0], normal = [1, 0, 0] }]\n");
    EXPECT_NEAR(whole / (M_PI * 400.0), 1.0, 0.01);
    EXPECT_NEAR(half / (M_PI * 200.0), 1.0, 0.01);
    // A wedge (x > 0 and y > 0) removes a quarter.
    const double wedge =
        covered("clip = [{ point = [0, 0, 0], normal = [1, 0, 0] }, { normal = [0, 1, 0] }]\n");
    EXPECT_NEAR(wedge / (M_PI * 300.0), 1.0, 0.01);
}

// The sphere (radius 20) cut through its center by z = 0, the half toward the eye removed: rays
// along -z hit the cut face at z = 0 with the plane's normal inside the radius and nothing
// outside; the disk's radius, from the area hit, is 20. Left open, the same rays meet the far
// hemisphere's inside instead, at z = -sqrt(400 - r^2).
TEST(ClipPlanes, ACutSphereShowsItsCutFaceAsADiskOfItsRadius) {
    test::SphereScene s;
    auto cast = [&](bool cap, bool nearest) {
        const Scene scene = buildScene(loadSceneDesc(s.scene(
            std::string(
                "[camera]\neye = [0, 0, 100]\nlook_at = [0, 0, 0]\n[[object]]\nvolume = \"sphere.vdb\"\n") +
            (nearest ? "interpolation = \"nearest\"\n" : "") +
            "clip = [{ point = [0, 0, 0], normal = [0, 0, 1], cap = " + (cap ? "true" : "false") + " }]\n")));
        struct Counts {
            double area = 0.0, worstDepth = 0.0, worstNormal = 0.0;
            int capHits = 0, misses = 0;
        } c;
        const double step = 0.25;
        for (double y = -24.0 + step / 2; y < 24.0; y += step)
            for (double x = -24.0 + step / 2; x < 24.0; x += step) {
                const Ray ray{Vec3(x, y, 100.0), Vec3(0, 0, -1)};
                Hit hit;
                const double r = std::hypot(x, y);
                if (!scene.intersect(ray, hit)) {
                    c.misses += r < 19.0;  // well inside the disk, every ray must hit
                    continue;
                }
                hit.object->surface(ray, hit);
                c.area += step * step;
                const double want = cap ? 0.0 : -std::sqrt(std::max(0.0, 400.0 - r * r));
                if (r < 19.0) {
                    c.worstDepth = std::max(c.worstDepth, std::abs(hit.pointWS[2] - want));
                    c.capHits += hit.part == 0;
                    if (cap) c.worstNormal = std::max(c.worstNormal, (hit.normalWS - Vec3(0, 0, 1)).length());
                }
            }
        return c;
    };
    for (bool nearest : {false, true}) {
        const auto capped = cast(true, nearest);
        EXPECT_EQ(capped.misses, 0);
        EXPECT_NEAR(std::sqrt(capped.area / M_PI), 20.0, nearest ? 0.5 : 0.1) << "nearest " << nearest;
        EXPECT_LT(capped.worstDepth, 1e-9);
        EXPECT_LT(capped.worstNormal, 1e-12);
        EXPECT_GT(capped.capHits, 4000);
    }
    const auto open = cast(false, false);
    EXPECT_EQ(open.capHits, 0);
    EXPECT_LT(open.worstDepth, 0.5);  // the far hemisphere, seen from inside
    EXPECT_NEAR(std::sqrt(open.area / M_PI), 20.0, 0.1);
}

}  // namespace
}  // namespace volt
