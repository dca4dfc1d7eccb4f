#include "SceneFixture.h"
#include "render/SceneBuild.h"
#include "render/SceneFile.h"
#include "render/Renderer.h"

#include <gtest/gtest.h>

#include <cmath>

namespace volt {
namespace {

double coveredPixels(const Image& image) {
    double n = 0;
    for (float a : image.alpha) n += a >= 0.5f ? 1 : 0;
    return n;
}

const char* kObject = R"(
[[light]]
type = "directional"
direction = [0, 0, 1]
[[object]]
volume = "sphere.vdb"
isovalue = 0.5
)";

TEST(Silhouette, PerspectiveSphereMatchesProjectedDisk) {
    test::SphereScene s;
    const double D = 100.0, R = 20.0, fov = 30.0;
    const int size = 400;
    const auto path = s.scene(
        "[image]\nwidth = 400\nheight = 400\n[camera]\neye = [0, 0, -100]\nlook_at = [0, 0, 0]\nfov = 30\n" +
        std::string(kObject));
    const Image image = render(buildScene(loadSceneDesc(path)));
    // On the axis the sphere projects to a disk of angular radius asin(R / D).
    const double rPixels = 0.5 * size * std::tan(std::asin(R / D)) / std::tan(0.5 * fov * M_PI / 180.0);
    const double expected = M_PI * rPixels * rPixels;
    EXPECT_NEAR(coveredPixels(image) / expected, 1.0, 0.01);
}

TEST(Silhouette, OrthographicSphereMatchesDisk) {
    test::SphereScene s;
    const auto path = s.scene(
        "[image]\nwidth = 400\nheight = 400\n[camera]\ntype = \"orthographic\"\neye = [0, 0, -100]\nlook_at "
        "= [0, 0, 0]\n"
        "height = 50\n" +
        std::string(kObject));
    const Image image = render(buildScene(loadSceneDesc(path)));
    const double rPixels = 20.0 / (50.0 / 400.0);
    EXPECT_NEAR(coveredPixels(image) / (M_PI * rPixels * rPixels), 1.0, 0.005);
    // Pixel by pixel: covered exactly where the pixel's center falls in the disk, but for at
    // most 0.5% of the silhouette's pixels.
    std::size_t inside = 0, differ = 0;
    for (int y = 0; y < 400; ++y)
        for (int x = 0; x < 400; ++x) {
            const double dx = x + 0.5 - 200.0, dy = y + 0.5 - 200.0;
            const bool disk = dx * dx + dy * dy < rPixels * rPixels;
            inside += disk;
            differ += disk != (image.alpha[std::size_t(y) * 400 + x] >= 0.5f);
        }
    EXPECT_LT(double(differ) / inside, 0.005) << differ << " of " << inside;
}

TEST(Shading, LambertianCenterPixelMatchesClosedForm) {
    // Light and camera both along -z: the sphere's nearest point faces both, N.L = 1.
    test::SphereScene s;
    const auto path = s.scene(R"([image]
width = 101
height = 101
[camera]
type = "orthographic"
eye = [0, 0, -100]
look_at = [0, 0, 0]
height = 50
[render]
ambient = 0.1
[[light]]
type = "directional"
direction = [0, 0, 1]
intensity = 0.8
[[object]]
volume = "sphere.vdb"
material = { color = [0.5, 0.25, 1.0], diffuse = 0.6, ambient = 0.2 }
)");
    const Image image = render(buildScene(loadSceneDesc(path)));
    const float* c = image.pixel(50, 50);
    const double k = 0.1 * 0.2 + 0.8 * 0.6;  // I_a k_a + I k_d (N.L)
    EXPECT_NEAR(c[0], 0.5 * k, 1e-3);
    EXPECT_NEAR(c[1], 0.25 * k, 1e-3);
    EXPECT_NEAR(c[2], 1.0 * k, 1e-3);
    // A pixel outside the disk shows the background.
    EXPECT_EQ(image.alpha[0], 0.0f);
}

}  // namespace
}  // namespace volt
