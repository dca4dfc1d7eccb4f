// The ray tracer's optics against independent computation: a mirror against a direct render of
// the mirrored scene, two facing mirrors against a geometric sum, a clear sphere against the scene
// without it, a shadow against its analytic outline, and the three isosurface methods against
// each other.
#include "SceneFixture.h"
#include "csg/CsgVolume.h"
#include "volume/Affine.h"
#include "render/SceneBuild.h"
#include "render/SceneFile.h"
#include "render/Isosurface.h"
#include "render/Renderer.h"
#include "support/TestMeshes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace volt {
namespace {

Image renderText(const test::SphereScene& s, const std::string& toml) {
    return render(buildScene(loadSceneDesc(s.scene(toml))));
}

// The share of pixels whose channels differ by more than `tolerance`, and the mean difference.
struct Difference {
    double fractionOver, mean;
};
Difference compare(const Image& a, const Image& b, float tolerance) {
    std::size_t over = 0, n = std::size_t(a.width) * a.height;
    double sum = 0.0;
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x) {
            float worst = 0.0f;
            for (int c = 0; c < 3; ++c) {
                const float d = std::abs(a.pixel(x, y)[c] - b.pixel(x, y)[c]);
                worst = std::max(worst, d);
                sum += d;
            }
            over += worst > tolerance;
        }
    return {double(over) / n, sum / (3.0 * n)};
}

const std::string kImage = "[image]\nwidth = 160\nheight = 120\n";

TEST(RayTracing, PlaneMirrorShowsTheMirroredScene) {
    test::SphereScene s;
    // Seen in the mirror x = 0: a ball at x = 15 (hidden from the camera itself), lit from x = 20.
    const Image mirrored = renderText(s, kImage + R"(
[camera]
eye = [40, 5, -10]
look_at = [0, 0, 5]
fov = 50
[[light]]
position = [20, 30, -10]
[[object]]
shape = "sphere"
radius = 6
transform = { translate = [15, 0, 5] }
visible = false
material = { color = [0.9, 0.3, 0.2], specular = 0.5, shininess = 30 }
[[object]]
shape = "plane"
normal = [1, 0, 0]
material = { diffuse = 0, reflection = 1 }
)");
    // The same, with the ball and the light mirrored to x < 0 and no mirror.
    const Image direct = renderText(s, kImage + R"(
[camera]
eye = [40, 5, -10]
look_at = [0, 0, 5]
fov = 50
[[light]]
position = [-20, 30, -10]
[[object]]
shape = "sphere"
radius = 6
transform = { translate = [-15, 0, 5] }
material = { color = [0.9, 0.3, 0.2], specular = 0.5, shininess = 30 }
)");
    const Difference d = compare(mirrored, direct, 0.01f);
    EXPECT_LT(d.fractionOver, 0.002);
    EXPECT_LT(d.mean, 1e-3);
    // And the ball is there: a tenth of the image, say.
    EXPECT_GT(
        compare(
            direct,
            renderText(s, kImage + "[camera]\neye = [40, 5, -10]\nlook_at = [0, 0, 5]\nfov = 50\n"
                                   "[[light]]\nposition = [0, 30, 0]\n[[object]]\nshape = \"plane\"\n"
                                   "normal = [1, 0, 0]\npoint = [-100, 0, 0]\nmaterial = { diffuse = 0 }\n"),
            0.01f)
            .fractionOver,
        0.02);
}

const std::string kBehind = R"(
[camera]
eye = [0, 12, -60]
look_at = [0, 4, 0]
fov = 40
[render]
max_depth = 6
ambient = 0.1
[[light]]
position = [30, 60, -40]
[[object]]
shape = "polygon"
vertices = [[-50, 0, -50], [50, 0, -50], [50, 0, 50], [-50, 0, 50]]
material = { color = [0.7, 0.7, 0.7] }
[[object]]
shape = "box"
size = [10, 10, 10]
transform = { translate = [4, 5, 15], rotate = [0, 30, 0] }
material = { color = [0.2, 0.5, 0.9], specular = 0.3 }
)";

TEST(RayTracing, ClearSphereOfIndexOneChangesNothing) {
    test::SphereScene s;
    const Image without = renderText(s, kImage + kBehind);
    const Image with = renderText(s, kImage + kBehind + R"(
[[object]]
shape = "sphere"
radius = 8
transform = { translate = [0, 8, 0] }
material = { color = [1, 1, 1], diffuse = 0, transmission = 1, ior = 1 }
)");
    const Difference d = compare(with, without, 0.01f);
    EXPECT_LT(d.fractionOver, 0.002);
    EXPECT_LT(d.mean, 1e-3);
    // Glass of index 1.5 does change it: the box is seen bent through the ball.
    const Image glass = renderText(s, kImage + kBehind + R"(
[[object]]
shape = "sphere"
radius = 8
transform = { translate = [0, 8, 0] }
material = { color = [1, 1, 1], diffuse = 0, transmission = 1, ior = 1.5 }
)");
    EXPECT_GT(compare(glass, without, 0.01f).fractionOver, 0.05);
}

TEST(RayTracing, SphereShadowMatchesItsAnalyticOutline) {
    test::SphereScene s;
    // Looking straight down on the floor y = 0; a ball that only casts its shadow.
    const Vec3 light(10, 60, -5), center(0, 10, 0);
    const double radius = 6.0, height = 60.0;
    const int size = 200;
    const Image image = renderText(s, "[image]\nwidth = 200\nheight = 200\n" + std::string(R"(
[camera]
type = "orthographic"
eye = [0, 100, 0]
look_at = [0, 0, 0]
up = [0, 0, 1]
height = 60
[render]
ambient = 0
[[light]]
position = [10, 60, -5]
[[object]]
shape = "sphere"
radius = 6
transform = { translate = [0, 10, 0] }
visible = false
[[object]]
shape = "plane"
material = { color = [1, 1, 1], diffuse = 1 }
)"));
    // The camera's right is look x up = -x, its up +z: pixel (i, j) sees the floor point below.
    std::size_t shadow = 0, wrong = 0;
    for (int j = 0; j < size; ++j)
        for (int i = 0; i < size; ++i) {
            const Vec3 p(-((i + 0.5) / size - 0.5) * height, 0.0, (0.5 - (j + 0.5) / size) * height);
            // Is the segment from p to the light blocked by the ball?
            const Vec3 d = light - p, m = p - center;
            const double a = d.dot(d), b = m.dot(d), c = m.dot(m) - radius * radius;
            const double disc = b * b - a * c;
            const bool blocked =
                disc >= 0.0 && (-b - std::sqrt(disc)) / a > 0.0 && (-b - std::sqrt(disc)) / a < 1.0;
            const bool dark = image.pixel(i, j)[0] < 0.05f;
            shadow += blocked;
            wrong += blocked != dark;
        }
    ASSERT_GT(shadow, 1000u);
    EXPECT_LT(double(wrong) / shadow, 0.01) << wrong << " of " << shadow;
}

// Geometric objects seen straight on against their closed-form outlines: a box's square, a
// sphere's disk, and an icosphere mesh (through Embree) the disk of its inscribed radius.
TEST(RayTracing, ShapesCoverTheirOutlines) {
    test::SphereScene s;
    test::writeObj(test::icosphere(20.0, 5), s.dir() / "ball.obj");
    auto covered = [&](const std::string& object) {
        const Image image =
            renderText(s,
                       "[image]\nwidth = 400\nheight = 400\n[camera]\ntype = \"orthographic\"\n"
                       "eye = [0, 0, -100]\nlook_at = [0, 0, 0]\nheight = 50\n[[light]]\n"
                       "type = \"directional\"\ndirection = [0, 0, 1]\n[[object]]\n" +
                           object);
        double n = 0;
        for (float a : image.alpha) n += a >= 0.5f;
        return n * (50.0 / 400.0) * (50.0 / 400.0);  // world area
    };
    EXPECT_NEAR(covered("shape = \"box\"\nsize = [30, 20, 10]\n") / (30.0 * 20.0), 1.0, 0.005);
    EXPECT_NEAR(covered("shape = \"sphere\"\nradius = 20\n") / (M_PI * 400.0), 1.0, 0.005);
    // The icosphere's vertices lie on the sphere; its silhouette is within its edge's sagitta.
    const double mesh = covered("shape = \"mesh\"\nmesh = \"ball.obj\"\n");
    EXPECT_NEAR(mesh / (M_PI * 400.0), 1.0, 0.005);
    EXPECT_LT(mesh, M_PI * 400.0);
}

// One ray per pixel of a 200 x 200 orthographic view of a volume-sampled ball of radius 20 voxels,
// straight at it and then at grazing offsets; the hit distances of each method.
// The distance of the hit point from the ball's center (0, 0, 1.9), or -1 for a miss.
std::vector<double> hits(const Volume& v, IsoMethod method, double step = 0.5,
                         Interpolation interpolation = Interpolation::Trilinear) {
    IsosurfaceSettings settings;
    settings.interpolation = interpolation;
    settings.method = method;
    settings.stepVoxels = step;
    const Isosurface iso(std::make_shared<const BrickField>(v.density, std::size_t(1) << 30),
                         Affine::fromTransform(v.transform()), settings);
    std::vector<double> t;
    for (int j = 0; j < 200; ++j)
        for (int i = 0; i < 200; ++i) {
            Ray ray{Vec3(-22.0 + 44.0 * (i + 0.5) / 200, -22.0 + 44.0 * (j + 0.5) / 200, -50.0),
                    Vec3(0.0, 0.0, 1.0)};
            Hit hit;
            t.push_back(iso.intersect(ray, hit) ? (ray.at(hit.t) - Vec3(0.0, 0.0, 1.9)).length() : -1.0);
        }
    return t;
}

TEST(RayTracing, IsosurfaceMethodsAgreeWhereTheyShouldAndDifferWhereTheyMust) {
    // The center off the macrocell lattice along the rays, so that no block boundary, where every
    // walk samples, happens to split every cap.
    const Volume ball = csg::buildVolume(lang::inlineSource("translate([0, 0, 1.9], sphere(20))"));
    const std::vector<double> analytic = hits(ball, IsoMethod::Analytic),
                              bisection = hits(ball, IsoMethod::Bisection),
                              nearest = hits(ball, IsoMethod::Bisection, 0.5, Interpolation::Nearest),
                              coarse = hits(ball, IsoMethod::Bisection, 8.0);
    std::size_t both = 0, mismatched = 0, coarseMissed = 0, coarseExtra = 0;
    double worstBisection = 0.0, nearestSum = 0.0, nearestWorst = 0.0;
    for (std::size_t k = 0; k < analytic.size(); ++k) {
        if ((analytic[k] < 0.0) != (bisection[k] < 0.0)) ++mismatched;
        coarseMissed += analytic[k] >= 0.0 && coarse[k] < 0.0;
        coarseExtra += analytic[k] < 0.0 && coarse[k] >= 0.0;
        if (analytic[k] < 0.0 || bisection[k] < 0.0 || nearest[k] < 0.0) continue;
        ++both;
        worstBisection = std::max(worstBisection, std::abs(analytic[k] - bisection[k]));
        nearestSum += std::abs(analytic[k] - nearest[k]);
        nearestWorst = std::max(nearestWorst, std::abs(analytic[k] - nearest[k]));
    }
    ASSERT_GT(both, 20000u);
    // Bisection and the cubic's root solve the same trilinear surface: the same hits, to 1e-3 voxel
    // (along the radius, so that grazing rays do not magnify it).
    EXPECT_LE(mismatched, 4u);
    EXPECT_LT(worstBisection, 1e-3);
    // The nearest voxel's face is off the smooth surface by a fraction of a voxel, and by no more
    // than a voxel's diagonal.
    EXPECT_GT(nearestSum / both, 0.1);
    EXPECT_LT(nearestWorst, std::sqrt(3.0));
    // A step longer than a macrocell samples only where the walk enters and leaves each one, and
    // jumps over grazing crossings that the cell-by-cell solution finds.
    EXPECT_GT(coarseMissed, 0u);
    EXPECT_EQ(coarseExtra, 0u);
    std::printf(
        "bisection vs analytic: %zu hit/miss mismatches, worst %.2e voxel; nearest: mean %.3f, worst %.3f "
        "voxel; "
        "an 8-voxel step missed %zu of the analytic hits\n",
        mismatched, worstBisection, nearestSum / both, nearestWorst, coarseMissed);
}

// Adaptive antialiasing is one stratified sample a pixel where that first image is flat, and
// exactly the full stratified render wherever a pixel differs from a neighbour by more than the
// threshold. A threshold no contrast reaches gives the first image alone.
TEST(RayTracing, AdaptiveSamplingSupersamplesExactlyTheEdges) {
    test::SphereScene s;
    const std::string scene = R"(
[camera]
eye = [0, 10, -80]
look_at = [0, 0, 0]
fov = 40
[[light]]
position = [30, 60, -40]
[[object]]
volume = "sphere.vdb"
material = { color = [0.9, 0.6, 0.3], specular = 0.4, shininess = 30 }
[[object]]
shape = "plane"
transform = { translate = [0, -20, 0] }
)";
    const std::string image = "[image]\nwidth = 120\nheight = 90\nsamples = 4\n";
    const Image all = renderText(s, image + scene), first = renderText(s, image + "adaptive = 1e9\n" + scene),
                adaptive = renderText(s, image + "adaptive = 0.1\n" + scene);
    auto same = [](const Image& a, const Image& b, int x, int y) {
        return std::equal(a.pixel(x, y), a.pixel(x, y) + 3, b.pixel(x, y));
    };
    auto contrast = [&](int x, int y, int nx, int ny) {
        if (nx < 0 || ny < 0 || nx >= first.width || ny >= first.height) return 0.0f;
        float d = 0.0f;
        for (int c = 0; c < 3; ++c) d += std::abs(first.pixel(x, y)[c] - first.pixel(nx, ny)[c]);
        return d;
    };
    int edges = 0, wrong = 0, single = 0;
    for (int y = 0; y < first.height; ++y)
        for (int x = 0; x < first.width; ++x) {
            const bool edge = std::max({contrast(x, y, x - 1, y), contrast(x, y, x + 1, y),
                                        contrast(x, y, x, y - 1), contrast(x, y, x, y + 1)}) > 0.1f;
            edges += edge;
            wrong += !same(adaptive, edge ? all : first, x, y);
            single += !same(first, all, x, y);
        }
    EXPECT_EQ(wrong, 0);
    // The sphere's outline and the horizon: a few percent of the image, not none and not all.
    EXPECT_GT(edges, 100);
    EXPECT_LT(edges, first.width * first.height / 4);
    // The first image is one sample, not the average of four, wherever the picture varies.
    EXPECT_GT(single, first.width * first.height / 4);
}

// Between two facing mirrors every ray bounces to max_depth (a weight of 0.99^64 is still traced),
// and each hit adds its ambient term: every pixel is the geometric sum of 65 of them. At
// max_depth 64 the tracer recurses 64 times with a batch of 64 rays at each depth
// (render/Ray.h), on the worker threads' stacks.
TEST(RayTracing, FacingMirrorsAddEveryBounceToMaxDepth) {
    test::SphereScene s;
    const Image image = renderText(s, R"(
[image]
width = 32
height = 32
samples = 4
[camera]
eye = [0, 0, -5]
look_at = [3, 2, 10]
fov = 60
[render]
max_depth = 64
ambient = 0.1
[[object]]
shape = "plane"
point = [0, 0, 10]
normal = [0, 0, -1]
material = { color = [0.5, 0.5, 0.5], diffuse = 0.7, reflection = 0.99 }
[[object]]
shape = "plane"
point = [0, 0, -10]
normal = [0, 0, 1]
material = { color = [0.5, 0.5, 0.5], diffuse = 0.7, reflection = 0.99 }
)");
    const double want = 0.1 * 0.7 * 0.5 * (1.0 - std::pow(0.99, 65)) / (1.0 - 0.99);
    double worst = 0.0;
    for (const float c : image.rgb) worst = std::max(worst, double(std::abs(c - want)));
    EXPECT_LT(worst, 1e-5 * want) << "each pixel should be " << want;
}

}  // namespace
}  // namespace volt

namespace volt {
namespace {

// The one rotation convention (volume/Affine.h), used by a scene's `transform.rotate` and the
// languages' rotate(): about x, then y, then z, each counterclockwise seen from the axis's
// positive end.
TEST(RayTracing, RotationsTurnAboutXThenYThenZ) {
    const struct {
        Vec3 degrees, from, to;
    } cases[] = {
        {{90, 0, 0}, {0, 1, 0}, {0, 0, 1}},   // about x: y to z
        {{0, 90, 0}, {0, 0, 1}, {1, 0, 0}},   // about y: z to x
        {{0, 0, 90}, {1, 0, 0}, {0, 1, 0}},   // about z: x to y
        {{90, 90, 0}, {0, 1, 0}, {1, 0, 0}},  // y to z by x, then z to x by y
        {{0, 90, 90}, {0, 0, 1}, {0, 1, 0}},  // z to x by y, then x to y by z
        {{360 * 1e6 + 180, 0, 0}, {0, 1, 0}, {0, -1, 0}},
    };
    for (const auto& c : cases) {
        EXPECT_NEAR((Affine::rotation(c.degrees).apply(c.from) - c.to).length(), 0.0, 1e-12) << c.degrees;
        EXPECT_NEAR((Affine::fromTRS(Vec3(0.0), c.degrees, Vec3(1.0)).apply(c.from) - c.to).length(), 0.0,
                    1e-12)
            << c.degrees;
    }
    // OpenVDB's row-vector matrix of the same map.
    const Affine m = Affine::fromTRS(Vec3(1, 2, 3), Vec3(30, 45, 60), Vec3(2, 3, 4));
    const Vec3 p(0.5, -1.5, 2.0);
    EXPECT_NEAR((m.toMat4().transform(p) - m.apply(p)).length(), 0.0, 1e-12);
}

}  // namespace
}  // namespace volt
