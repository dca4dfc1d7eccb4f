// Cut planes against a direct point-in-region test, and a cut sphere's silhouette against the
// area of the half disk that remains.

#include "SceneFixture.h"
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

}  // namespace
}  // namespace volt
