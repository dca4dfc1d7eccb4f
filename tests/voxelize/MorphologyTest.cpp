// SWC morphologies: the reader, the round cone's distance, the sampled volume against closed
// forms, and NEURON's traced pyramidal cell (the neuron package's pyramid.nrn).
#include "TempDir.h"
#include "support/IsoVolume.h"
#include "support/RunVolt.h"
#include "volume/VolumeFile.h"
#include "voxelize/Morphology.h"
#include "voxelize/SampleShape.h"
#include "mesh/TriangleMesh.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace volt {
namespace {

using test::TempDir;

// The volume inside the sampled solid's 0.5 surface, in world units (the grid's voxel size).
double sampledVolume(const Volume& v) { return test::isoVolume(*v.density); }

// The round cone's volume: the cap of sphere a below the tangent circle, the frustum between the
// tangent circles, and the cap of sphere b above its tangent circle (s = sin of the side's slope).
double roundConeVolume(double ra, double rb, double length) {
    const double s = (ra - rb) / length, c2 = 1.0 - s * s;
    auto cap = [](double r, double height) { return M_PI * height * height * (3.0 * r - height) / 3.0; };
    const double frustum = M_PI * length * c2 * c2 * (ra * ra + ra * rb + rb * rb) / 3.0;
    return cap(ra, ra * (1.0 + s)) + frustum + cap(rb, rb * (1.0 - s));
}

Morphology readText(const TempDir& dir, const std::string& text) {
    return readSwc(dir.write("cell.swc", text));
}

TEST(Morphology, OneConeSampledAgainstItsVolume) {
    initializeOpenVDB();
    TempDir dir;
    // Along a slanted axis so that no face lines up with the voxels.
    const Morphology cone = readText(dir, "# a tapered segment\n1 1 0 0 0 3 -1\n2 3 12 14 8 1.5 1\n");
    ASSERT_EQ(cone.points.size(), 2u);
    EXPECT_EQ(cone.trees(), 1u);
    const double length = std::sqrt(12.0 * 12 + 14 * 14 + 8 * 8);
    EXPECT_DOUBLE_EQ(cone.length(), length);
    for (double h : {0.25, 0.2}) {  // the thin end 6 and 7.5 voxels across its radius
        const Volume v = sampleShape(MorphologyShape(cone, 0.0), SampleSettings{.voxelSize = h});
        const double exact = roundConeVolume(3.0, 1.5, length);
        EXPECT_NEAR(sampledVolume(v) / exact, 1.0, 0.005) << "voxel size " << h;
    }
    // A lone point is its sphere.
    const Morphology ball = readText(dir, "7 1 1 2 3 4.0 -1\n");
    const Volume v = sampleShape(MorphologyShape(ball, 0.0), SampleSettings{.voxelSize = 0.2});
    EXPECT_NEAR(sampledVolume(v) / (4.0 / 3.0 * M_PI * 64.0), 1.0, 0.005);
}

TEST(Morphology, RoundConeDistanceIsExact) {
    // Points at known distances along the outward normals of the surface, outside and a little
    // inside (less than the small sphere's radius): on the side (normal (cos t) radial + (sin t)
    // axial) and on each sphere beyond its tangent circle.
    const openvdb::Vec3d a(0, 0, 0), b(0, 10, 0);
    const double ra = 3.0, rb = 1.0, s = (ra - rb) / 10.0, c = std::sqrt(1 - s * s);
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> unit(0.0, 1.0), offset(-0.3, 4.0);
    double worst = 0.0;
    for (int i = 0; i < 3000; ++i) {
        const double phi = 2 * M_PI * unit(rng), t = offset(rng);
        const openvdb::Vec3d radial(std::cos(phi), 0, std::sin(phi)), axis(0, 1, 0);
        openvdb::Vec3d foot, normal;
        switch (i % 3) {
        case 0: {  // the side, between the tangent circles
            const double l = unit(rng);
            foot = (a + (radial * c + axis * s) * ra) * (1 - l) + (b + (radial * c + axis * s) * rb) * l;
            normal = radial * c + axis * s;
            break;
        }
        case 1: {  // sphere a, below its tangent circle: polar angle from -axis up to the circle
            const double theta = unit(rng) * (M_PI / 2 + std::asin(s));
            normal = -axis * std::cos(theta) + radial * std::sin(theta);
            foot = a + normal * ra;
            break;
        }
        default: {  // sphere b, above its tangent circle
            const double theta = unit(rng) * (M_PI / 2 - std::asin(s));
            normal = axis * std::cos(theta) + radial * std::sin(theta);
            foot = b + normal * rb;
        }
        }
        worst = std::max(worst, std::abs(roundConeDistance(foot + normal * t, a, ra, b, rb) - t));
    }
    EXPECT_LT(worst, 1e-12);
}

TEST(Morphology, ThinNeuritesRaisedToTheMinimumRadius) {
    TempDir dir;
    const Morphology thin = readText(dir, "1 3 0 0 0 0.1 -1\n2 3 20 0 0 0.1 1\n3 3 20 20 0 2.0 2\n");
    const MorphologyShape raised(thin, 0.5);
    EXPECT_EQ(raised.thickened(), 2u);
    EXPECT_NEAR(raised.signedDistance({10, 0, 0}), -0.5, 1e-12);  // on the thin segment's axis
    EXPECT_NEAR(MorphologyShape(thin, 0.0).signedDistance({10, 0, 0}), -0.1, 1e-12);
}

TEST(Morphology, BrokenFilesAreClearErrors) {
    TempDir dir;
    auto errorOf = [&](const std::string& text) -> std::string {
        const auto path = dir.write("bad.swc", text);
        try {
            readSwc(path);
        } catch (const MeshError& e) {
            return std::string(e.what()).substr(path.string().size());
        }
        return "";
    };
    EXPECT_EQ(errorOf("1 1 0 0 0 1 -1\n2 3 0 x 0 1 1\n"), ":2:7: 'x' is not a number (a coordinate)");
    EXPECT_EQ(errorOf("1 1 0 0 0 1\n2 3 0 0 0 1 1\n"), ":1:12: the line ends where a parent id should be");
    EXPECT_EQ(errorOf("1 1 0 0 0 1 -1 9\n"),
              ":1:16: expected seven numbers a line (id type x y z radius parent), found more");
    EXPECT_EQ(errorOf("1 1 0 0 0 -2 -1\n"), ":1:11: a radius must not be negative");
    EXPECT_EQ(errorOf("1 1 0 0 0 1 -1\n1 3 0 0 0 1 1\n"), ":2:1: point id 1 appears twice");
    EXPECT_EQ(errorOf("1 1 0 0 0 1 -1\n2 3 0 0 0 1 5\n"), ":2:13: parent 5 is not a point of the file");
    EXPECT_EQ(errorOf("# only a comment\n"), ": no points (an SWC line is id type x y z radius parent)");
    EXPECT_EQ(errorOf("1 1 0 0 nan 1 -1\n"), ":1:9: 'nan' is not a finite number (a coordinate)");
    // A parent given after its child is fine.
    EXPECT_EQ(errorOf("2 3 5 0 0 1 1\n1 1 0 0 0 1 -1\n"), "");
}

// The neuron package's pyramidal cell, converted by NEURON itself (samples/figure9/nrn2swc.hoc):
// its header counts 43 branches totaling 5349.55 um; voxelized, every traced point lies inside.
TEST(Morphology, NeuronPyramidalCell) {
    const std::filesystem::path nrn = "/usr/share/nrn/demo/pyramid.nrn";
    if (!std::filesystem::exists(nrn) || test::shell("command -v nrniv").code != 0)
        GTEST_SKIP() << "the neuron package is not installed";
    initializeOpenVDB();
    TempDir dir;
    const auto swc = dir / "cell.swc";
    const test::Result r = test::shell(
        "cd " + dir.path().string() + " && nrniv -nobanner -c 'strdef src, dst' -c 'src = \"" + nrn.string() +
        "\"' -c 'dst = \"" + swc.string() + "\"' " VOLT_SOURCE_DIR "/samples/figure9/nrn2swc.hoc");
    ASSERT_EQ(r.code, 0) << r.output;
    const Morphology cell = readSwc(swc);
    EXPECT_EQ(cell.points.size(), 2116u);  // NEURON's 3-D points of all 79 sections
    EXPECT_EQ(cell.trees(), 1u);
    double dendrites = 0.0;
    for (const MorphologyPoint& p : cell.points)
        if (p.parent >= 0 && p.type == 3 && cell.points[std::size_t(p.parent)].type == 3)
            dendrites += (p.position - cell.points[std::size_t(p.parent)].position).length();
    EXPECT_NEAR(dendrites, 5349.55, 0.01);

    const test::Result v =
        test::volt("voxelize " + swc.string() + " -o " + (dir / "cell.vdb").string() + " --voxel-size 1.5");
    ASSERT_EQ(v.code, 0) << v.output;
    const Volume volume = readVolume(dir / "cell.vdb");
    auto acc = volume.density->getConstAccessor();
    int outside = 0;
    for (const MorphologyPoint& p : cell.points) {
        const openvdb::Vec3d i = volume.transform().worldToIndex(p.position);
        outside += acc.getValue(openvdb::Coord::round(i)) < 0.5f;
    }
    EXPECT_EQ(outside, 0);
}

}  // namespace
}  // namespace volt
