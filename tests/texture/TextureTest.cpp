#include "TempDir.h"
#include "csg/CsgVolume.h"
#include "support/LanguageError.h"
#include "support/TestImages.h"
#include "texture/Noise.h"
#include "texture/TextureFunctions.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace volt {
namespace {

using openvdb::Vec3d;

SolidTexturePtr tex(const std::string& expression) { return parseTexture(lang::inlineSource(expression)); }

std::string errorOf(const std::string& expression) {
    return test::languageError([&] { tex(expression); });
}

void expectColor(const Vec3d& got, const Vec3d& want, double tol = 1e-12) {
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(got[k], want[k], tol) << "channel " << k;
}

TEST(PerlinNoise, ZeroOnTheLatticeBoundedAndSeeded) {
    const PerlinNoise a(1), b(1), c(2);
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(-300.0, 300.0);
    double largest = 0.0, differ = 0.0;
    for (int i = 0; i < 20000; ++i) {
        const Vec3d p(u(rng), u(rng), u(rng));
        const Vec3d lattice(std::floor(p[0]), std::floor(p[1]), std::floor(p[2]));
        EXPECT_EQ(a(lattice), 0.0);
        EXPECT_EQ(a(p), b(p));  // the same seed, the same noise
        differ += std::abs(a(p) - c(p));
        largest = std::max(largest, std::abs(a(p)));
        // Continuous: a step of 1e-4 moves it by at most about its largest slope times the step.
        EXPECT_LT(std::abs(a(p) - a(p + Vec3d(1e-4, 0, 0))), 1e-3);
    }
    EXPECT_LE(largest, 1.05);
    EXPECT_GT(largest, 0.5);          // not flat
    EXPECT_GT(differ / 20000, 0.05);  // another seed, another noise
}

TEST(Textures, CheckerBoundariesFallOnMultiplesOfTheSize) {
    const auto t = tex("checker(size = 2.5, colors = [[1, 0, 0], [0, 0, 1]])");
    const Vec3d red(1, 0, 0), blue(0, 0, 1);
    // Parity of floor(x/2.5) + floor(y/2.5) + floor(z/2.5); -1e-9 lies in the cell below 0.
    expectColor(t->color(Vec3d(0.1, 0.1, 0.1), 0.0), red);
    expectColor(t->color(Vec3d(-1e-9, 0.1, 0.1), 0.0), blue);
    for (int k = -4; k <= 4; ++k) {
        const double edge = 2.5 * k;
        const bool evenBelow = ((k - 1) % 2 + 2) % 2 == 0;
        expectColor(t->color(Vec3d(edge - 1e-9, 1.0, 1.0), 0.0), evenBelow ? red : blue);
        expectColor(t->color(Vec3d(edge + 1e-9, 1.0, 1.0), 0.0), evenBelow ? blue : red);
        expectColor(t->color(Vec3d(1.0, 1.0, edge + 1e-9), 0.0), t->color(Vec3d(1.0, 1.0, edge + 2.4), 0.0));
    }
}

TEST(Textures, WoodAndMarbleWithoutTurbulenceAreTheirClosedForms) {
    const auto wood =
        tex("wood(scale = 3, axis = [0, 1, 0], center = [1, 0, 2], turbulence = 0, colors = [[0, 0, 0], [1, "
            "1, 1]])");
    const auto marble =
        tex("marble(scale = 4, direction = [0, 0, 2], turbulence = 0, colors = [[0, 0, 0], [1, 0.5, 0]])");
    std::mt19937 rng(9);
    std::uniform_real_distribution<double> u(-20.0, 20.0);
    for (int i = 0; i < 1000; ++i) {
        const Vec3d p(u(rng), u(rng), u(rng));
        const double r = std::hypot(p[0] - 1.0, p[2] - 2.0);
        expectColor(wood->color(p, 0.0), Vec3d(0.5 - 0.5 * std::cos(2.0 * M_PI * r / 3.0)), 1e-9);
        const double m = 0.5 + 0.5 * std::sin(2.0 * M_PI * p[2] / 4.0);
        expectColor(marble->color(p, 0.0), Vec3d(m, 0.5 * m, 0.0), 1e-9);
    }
}

TEST(Textures, BandsValueRampsMixAndTransforms) {
    const auto bands =
        tex("bands(width = 2, direction = [0, 1, 0], colors = [[1, 0, 0], [0, 1, 0], [0, 0, 1]])");
    expectColor(bands->color(Vec3d(5, 0.5, 5), 0.0), Vec3d(1, 0, 0));
    expectColor(bands->color(Vec3d(5, 2.5, 5), 0.0), Vec3d(0, 1, 0));
    expectColor(bands->color(Vec3d(5, 4.5, 5), 0.0), Vec3d(0, 0, 1));
    expectColor(bands->color(Vec3d(5, -0.5, 5), 0.0), Vec3d(0, 0, 1));

    // Three colors over [10, 30]: 20 is the middle one, 25 halfway to the last.
    const auto value = tex("value(colors = [[0, 0, 0], [1, 0, 0], [1, 1, 1]], low = 10, high = 30)");
    expectColor(value->color(Vec3d(0.0), 20.0), Vec3d(1, 0, 0));
    expectColor(value->color(Vec3d(0.0), 25.0), Vec3d(1, 0.5, 0.5));
    expectColor(value->color(Vec3d(0.0), -5.0), Vec3d(0, 0, 0));

    expectColor(tex("mix([1, 0, 0], [0, 0, 1], 0.25)")->color(Vec3d(0.0), 0.0), Vec3d(0.75, 0, 0.25));
    expectColor(tex("mix(color([1, 0, 0]), [0, 0, 1], color([1, 1, 1]))")->color(Vec3d(0.0), 0.0),
                Vec3d(0, 0, 1));
    // A noise mask: where it is white the second texture, where black the first.
    const auto masked = tex("mix([1, 0, 0], [0, 0, 1], noise(scale = 3, seed = 4))");
    const auto mask = tex("noise(scale = 3, seed = 4)");
    const Vec3d p(1.3, -2.2, 0.7), m = mask->color(p, 0.0);
    const double lum = 0.2126 * m[0] + 0.7152 * m[1] + 0.0722 * m[2];
    expectColor(masked->color(p, 0.0), Vec3d(1.0 - lum, 0.0, lum));

    // Moving a texture moves its pattern: translate by +1 in x puts the origin's color at x = 1.
    const auto checker = tex("checker(size = 1)");
    const auto moved = tex("translate([1, 0, 0], checker(size = 1))");
    const auto turned =
        tex("rotate([0, 0, 90], bands(width = 1, direction = [1, 0, 0], colors = [[1, 0, 0], [0, 1, 0]]))");
    const auto scaled = tex("scale(2, checker(size = 1))");
    for (double x : {-2.7, -0.3, 0.4, 1.6}) {
        expectColor(moved->color(Vec3d(x + 1.0, 0.5, 0.5), 0.0), checker->color(Vec3d(x, 0.5, 0.5), 0.0));
        expectColor(scaled->color(Vec3d(2.0 * x, 0.5, 0.5), 0.0), checker->color(Vec3d(x, 0.25, 0.25), 0.0));
    }
    // Bands across x turned 90 degrees about z run across y.
    expectColor(turned->color(Vec3d(0.0, 0.5, 0.0), 0.0), Vec3d(1, 0, 0));
    expectColor(turned->color(Vec3d(0.0, 1.5, 0.0), 0.0), Vec3d(0, 1, 0));
}

TEST(Textures, ImageProjectionsSampleTheRightTexels) {
    test::TempDir dir;
    ASSERT_TRUE(test::writeRedGreenTexture(dir / "rg.png"));  // left texel red, right green
    const std::string path = (dir / "rg.png").string();
    // Planar along z, 4 units wide: texel centers at x = 1 and x = 3, repeating every 4.
    const auto planar = tex("image(\"" + path + "\", width = 4, height = 1)");
    expectColor(planar->color(Vec3d(1, 0.3, 7), 0.0), Vec3d(1, 0, 0));
    expectColor(planar->color(Vec3d(3, 0.3, -7), 0.0), Vec3d(0, 1, 0));
    expectColor(planar->color(Vec3d(2, 0.3, 0), 0.0), Vec3d(0.5, 0.5, 0));  // bilinear halfway
    expectColor(planar->color(Vec3d(-3, 0.3, 0), 0.0), Vec3d(1, 0, 0));     // repeated
    // Cylindrical about z: u is the angle from +x over 2 pi, so a quarter turn is the left
    // texel's center and three quarters (angle -pi/2) the right one's.
    const auto cylinder = tex("image(\"" + path + "\", projection = \"cylindrical\")");
    expectColor(cylinder->color(Vec3d(0, 5, 1), 0.0), Vec3d(1, 0, 0));
    expectColor(cylinder->color(Vec3d(0, -5, 1), 0.0), Vec3d(0, 1, 0));
    const auto sphere = tex("image(\"" + path + "\", projection = \"spherical\", origin = [1, 1, 1])");
    expectColor(sphere->color(Vec3d(1, 3, 2), 0.0), Vec3d(1, 0, 0));
    // In a .texture file a relative path is taken from the file's folder.
    const auto file = dir.write("picture.texture", "image(\"rg.png\", width = 4, height = 1)\n");
    expectColor(parseTexture(lang::loadSource(file.string()))->color(Vec3d(1, 0, 0), 0.0), Vec3d(1, 0, 0));
    EXPECT_EQ(errorOf("image(\"" + path + "\", projection = \"conical\")"),
              "<expr>:1: image(): unknown projection 'conical' (planar, cylindrical or spherical)");
    EXPECT_EQ(errorOf("image(\"" + (dir / "none.png").string() + "\")")
                  .rfind("<expr>:1: image(): " + (dir / "none.png").string(), 0),
              0u);
}

TEST(Textures, ErrorsPointAtTheExpression) {
    EXPECT_EQ(errorOf("marbel(scale = 4)"), "<expr>:1: unknown function 'marbel' (did you mean 'marble'?)");
    EXPECT_EQ(errorOf("marble(scal = 4)"),
              "<expr>:8: marble() has no argument 'scal' (did you mean 'scale'?)");
    EXPECT_EQ(errorOf("wood(scale = -1)"), "<expr>:1: wood(): scale must be positive");
    EXPECT_EQ(errorOf("noise(seed = 1.5)"), "<expr>:1: noise(): seed must be a whole number >= 0");
    EXPECT_EQ(errorOf("marble(turbulence = -1)"), "<expr>:1: marble(): turbulence must not be negative");
    EXPECT_EQ(errorOf("color([1, -0.2, 0])"), "<expr>:1: color(): rgb must not have a negative component");
    EXPECT_EQ(errorOf("checker(colors = [[1, 1, 1], [-1, 0, 0]])"),
              "<expr>:1: checker(): each of colors must not have a negative component");
    EXPECT_EQ(errorOf("mix(marble(), wood(), 1.5)"), "<expr>:1: mix(): by 1.5 is not in [0, 1]");
    EXPECT_EQ(
        errorOf("checker(colors = [1, 0, 0])"),
        "<expr>:18: checker(): 'colors' takes a list of vectors [[x, y, z], ...], not a vector [x, y, z]");
    EXPECT_EQ(errorOf("4"), "<expr>:1: the texture must be a texture, not a number");
    EXPECT_EQ(errorOf("m = marble()\nmix(m, wood(), \"x\")"),
              "<expr>:2:16: mix(): 'by' takes a texture or a number, not a string");
}

}  // namespace
}  // namespace volt
