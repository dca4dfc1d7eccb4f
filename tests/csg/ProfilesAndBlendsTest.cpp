// Profiles made solid (extrude, revolve) and the operations of distances (offset, shell, blends),
// each against its closed form: enclosed volumes from the 0.5 isosurface, radii where the
// sampled density crosses 0.5.
#include "csg/CsgVolume.h"
#include "csg/Evaluate.h"
#include "lang/Parser.h"
#include "support/IsoVolume.h"
#include "support/LanguageError.h"

#include <openvdb/tools/Interpolation.h>

#include <gtest/gtest.h>

#include <cmath>

namespace volt::csg {
namespace {

using openvdb::Vec3d;

Volume build(const std::string& text, double voxelSize = 0.25) {
    return buildVolume(lang::inlineSource(text), {.voxelSize = voxelSize});
}
double volumeOf(const std::string& text, double voxelSize = 0.25) {
    return test::isoVolume(*build(text, voxelSize).density);
}

// Where the density crosses 0.5 on the segment from `inside` to `outside` (world units), by
// bisection on the trilinear reconstruction.
double crossing(const Volume& v, const Vec3d& inside, const Vec3d& outside) {
    const double h = v.density->voxelSize()[0];
    auto density = [&](double t) {
        const Vec3d p = (inside + (outside - inside) * t) / h;
        return openvdb::tools::BoxSampler::sample(v.density->tree(), p);
    };
    double lo = 0.0, hi = 1.0;
    EXPECT_GT(density(lo), 0.5);
    EXPECT_LT(density(hi), 0.5);
    for (int i = 0; i < 50; ++i) (density(0.5 * (lo + hi)) > 0.5 ? lo : hi) = 0.5 * (lo + hi);
    return (outside - inside).length() * lo;
}

std::string errorOf(const std::string& text) {
    return test::languageError([&] { build(text); });
}

TEST(CsgProfiles, ExtrudedProfilesHaveTheirVolumes) {
    // A square 20 x 20 extruded 15: straight, twisted (the section's area is kept), tapered.
    EXPECT_NEAR(volumeOf("extrude(rectangle(20, 20), 15)") / 6000.0, 1.0, 0.002);
    EXPECT_NEAR(volumeOf("extrude(rectangle(20, 20), 15, twist = 90)") / 6000.0, 1.0, 0.003);
    // Tapered to half: A h (1 + s + s^2) / 3.
    EXPECT_NEAR(volumeOf("extrude(rectangle(20, 20), 15, scale = 0.5)") / 3500.0, 1.0, 0.003);
    // A tube: the difference of two circles; a triangle of area 150 from polygon().
    EXPECT_NEAR(volumeOf("extrude(difference(circle(10), circle(6)), 10)") / (M_PI * 64 * 10), 1.0, 0.002);
    EXPECT_NEAR(volumeOf("extrude(polygon([[0, 0, 0], [30, 0, 0], [0, 10, 0]]), 8)") / (150.0 * 8), 1.0,
                0.003);
    // Profiles move in their plane: two squares side by side, one turned, as one profile.
    EXPECT_NEAR(volumeOf("extrude(union(rectangle(10, 10), translate([20, 0, 0], rotate([0, 0, 45], "
                         "rectangle(10, 10)))), 5)") /
                    1000.0,
                1.0, 0.003);
}

TEST(CsgProfiles, RevolvedProfilesHaveTheirVolumes) {
    // A rectangle 6 wide (x from 12 to 18), 10 high: a thick tube, pi (18^2 - 12^2) 10.
    const double tube = M_PI * (18 * 18 - 12 * 12) * 10;
    EXPECT_NEAR(volumeOf("revolve(translate([15, 0, 0], rectangle(6, 10)))") / tube, 1.0, 0.002);
    EXPECT_NEAR(volumeOf("revolve(translate([15, 0, 0], rectangle(6, 10)), degrees = 90)") / (tube / 4), 1.0,
                0.004);
    EXPECT_NEAR(volumeOf("revolve(translate([15, 0, 0], rectangle(6, 10)), 270)") / (tube * 3 / 4), 1.0,
                0.003);
    // A circle of radius 4 at 12: the torus, 2 pi^2 R r^2.
    EXPECT_NEAR(volumeOf("revolve(translate([12, 0, 0], circle(4)))") / (2 * M_PI * M_PI * 12 * 16), 1.0,
                0.002);
    // A quarter turn starts at +x and goes on toward -z, as rotate([0, a, 0]) turns.
    const Volume quarter = build("revolve(translate([15, 0, 0], rectangle(6, 10)), 90)");
    auto density = [&](const Vec3d& p) {
        return openvdb::tools::BoxSampler::sample(quarter.density->tree(), p / 0.25);
    };
    EXPECT_GT(density({10.6, 0, -10.6}), 0.99);
    EXPECT_LT(density({10.6, 0, 10.6}), 0.01);
}

TEST(CsgDistances, OffsetsAndShells) {
    // A sphere of radius 10 grown by 2 and shrunk by 2: the 0.5 surface at radius 12 and 8.
    for (const double r : {2.0, -2.0}) {
        const Volume v = build("offset(" + std::to_string(r) + ", sphere(10))");
        for (const Vec3d& dir : {Vec3d(1, 0, 0), Vec3d(0, 1, 1).unit(), Vec3d(-1, 2, -2).unit()})
            EXPECT_NEAR(crossing(v, Vec3d(0.0), dir * 20.0), 10.0 + r, 0.02) << r;
    }
    // A box 20 x 10 x 6 grown by 2: abc + 2r(ab + bc + ca) + pi r^2 (a + b + c) + 4/3 pi r^3.
    const double a = 20, b = 10, c = 6, r = 2;
    const double rounded =
        a * b * c + 2 * r * (a * b + b * c + c * a) + M_PI * r * r * (a + b + c) + 4.0 / 3 * M_PI * r * r * r;
    EXPECT_NEAR(volumeOf("offset(2, box([20, 10, 6]))") / rounded, 1.0, 0.002);
    // An offset of a union keeps its distance: two balls, each grown.
    EXPECT_NEAR(volumeOf("offset(1, union(sphere(5), translate([20, 0, 0], sphere(5))))") /
                    (2 * 4.0 / 3 * M_PI * 216),
                1.0, 0.003);
    // A shell 2 thick inside a ball of radius 10.
    EXPECT_NEAR(volumeOf("shell(2, sphere(10))") / (4.0 / 3 * M_PI * (1000 - 512)), 1.0, 0.003);
}

// Two slabs meeting at a right angle along z: an L, concave at the origin. A blended union fills
// the corner with an arc of the radius tangent to both faces, centered at (r, r); a blended
// intersection rounds a convex edge with an arc centered r inside it.
TEST(CsgDistances, BlendsMakeFilletsOfTheirRadius) {
    const std::string a = "translate([0, -10, 0], box([40, 20, 40]))";  // y from -20 to 0
    const std::string b = "translate([-10, 0, 0], box([20, 40, 40]))";  // x from -20 to 0
    for (const double r : {2.0, 4.0, 6.0}) {
        const Volume v = build("blend(" + a + ", " + b + ", " + std::to_string(r) + ")");
        // Along the diagonal from inside the corner out: the arc at r (1 - 1 / sqrt 2) on each axis.
        const double t = crossing(v, Vec3d(-2, -2, 0), Vec3d(8, 8, 0)) / std::sqrt(2.0) - 2.0;
        EXPECT_NEAR(t / (1.0 - 1.0 / std::sqrt(2.0)), r, 0.03) << r;
        // Beyond the fillet the faces are where they were.
        EXPECT_NEAR(crossing(v, Vec3d(r + 3, -3, 0), Vec3d(r + 3, 3, 0)), 3.0, 0.02);
    }
    // The convex edge where a's face x = 20 meets c's face y = -10, rounded by 4.
    const std::string c = "translate([10, 10, 0], box([40, 40, 40]))";  // x, y from -10 to 30
    const Volume v = build("blend_intersection(box([40, 40, 40]), " + c + ", 4)");
    const Vec3d center(16, -6, 0), out = Vec3d(1, -1, 0).unit();
    EXPECT_NEAR(crossing(v, center, center + out * 8.0), 4.0, 0.03);
    // Without the blend the corner is sharp: the surface along that line lies at 4 sqrt 2.
    const Volume sharp = build("intersection(box([40, 40, 40]), " + c + ")");
    EXPECT_NEAR(crossing(sharp, center, center + out * 8.0), 4.0 * std::sqrt(2.0), 0.1);
    // A blended difference: a ball of radius 10 with a groove left by a slab through its middle.
    EXPECT_LT(volumeOf("blend_difference(sphere(10), box([40, 2, 40]), 1)"),
              volumeOf("difference(sphere(10), box([40, 2, 40]))"));
}

TEST(CsgProfiles, ErrorsSayWhatIsWrong) {
    EXPECT_EQ(errorOf("union(sphere(1), circle(1))"),
              "<expr>:1: union(): combines shapes or profiles, not both (argument 2)");
    EXPECT_EQ(errorOf("circle(3)"), "<expr>:1: the model must be a shape, not a profile");
    EXPECT_EQ(errorOf("revolve(circle(3))"),
              "<expr>:1: revolve(): the profile must lie at x >= 0, on one side of the axis (it reaches x = "
              "-3.000000)");
    EXPECT_EQ(errorOf("extrude(circle(3), 5, scale = 0)"), "<expr>:1: extrude(): scale must be positive");
    EXPECT_EQ(errorOf("extrude(translate([0, 0, 1], circle(3)), 5)"),
              "<expr>:9: translate(): a profile stays in the xy plane: move it by [x, y, 0]");
    EXPECT_EQ(errorOf("extrude(rotate([90, 0, 0], circle(3)), 5)"),
              "<expr>:9: rotate(): a profile stays in the xy plane: rotate it about z only, [0, 0, degrees]");
    EXPECT_EQ(errorOf("extrude(polygon([[0, 0, 0], [1, 0, 1], [0, 1, 0]]), 5)"),
              "<expr>:9: polygon(): a profile's vertices lie in the xy plane (z = 0)");
    EXPECT_EQ(errorOf("offset(1, color([1, 0, 0], sphere(2)))"),
              "<expr>:1: offset(): offset() of a color(): color the result instead");
    EXPECT_EQ(errorOf("shell(0, sphere(2))"), "<expr>:1: shell(): the thickness must be positive");
    EXPECT_EQ(errorOf("blend(sphere(1), sphere(2), -1)"), "<expr>:1: blend(): the radius must be positive");
}

}  // namespace
}  // namespace volt::csg
