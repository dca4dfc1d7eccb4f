// The paper's Figure 2 parts as the samples build them: the nut's threaded bore where the model
// puts it, and the bolt's thread fitting the nut's.
#include "csg/CsgVolume.h"
#include "csg/Evaluate.h"
#include "csg/SampleSolid.h"
#include "lang/Parser.h"
#include "support/IsoVolume.h"
#include "volume/VolumeFile.h"
#include "voxelize/ScrewThread.h"

#include <openvdb/tools/Interpolation.h>

#include <gtest/gtest.h>

#include <cmath>

namespace volt::csg {
namespace {

using openvdb::Vec3d;

Model load(const std::string& name) {
    initializeOpenVDB();
    const lang::Source src = lang::loadSource(std::string(VOLT_SOURCE_DIR) + "/samples/" + name);
    return evaluate(lang::parse(src), src);
}

SampleSettings at(const Model& m) {
    SampleSettings s;
    s.voxelSize = *m.voxelSize;
    return s;
}

// nut.csg is translate(offset, difference(body, thread)): the thread is the bore's model.
struct Bore {
    const ScrewThread* thread;
    Vec3d offset;
};
Bore boreOf(const Model& nut) {
    const Solid& moved = *nut.solid;
    EXPECT_EQ(moved.kind, Solid::Kind::Transform);
    const Solid& cut = *moved.children.at(0);
    EXPECT_EQ(cut.kind, Solid::Kind::Difference);
    return {dynamic_cast<const ScrewThread*>(cut.children.at(1)->shape.get()), moved.toParent.offset};
}

// The bore's radius, as a thread gauge takes it: the pitch radius, where material and groove
// share the circumference-by-height equally, over four pitches through the nut's middle. And
// the flanks ray by ray. (Within a quarter of the depth of the crest and root flats, 1.5 and 0.75 voxels wide
// here, the corners are rounded off by trilinear reconstruction: about 0.1 and 0.2 voxel, a sampling limit.)
TEST(SampleModels, NutBoreOnItsIsosurface) {
    const Model nut = load("nut.csg");
    const Bore bore = boreOf(nut);
    ASSERT_NE(bore.thread, nullptr);
    const Volume v = sampleSolid(*nut.solid, at(nut));
    const double h = *nut.voxelSize, pitch = bore.thread->pitch();
    const auto acc = v.density->getConstAccessor();
    auto isoMaterial = [&](const Vec3d& p) { return openvdb::tools::BoxSampler::sample(acc, p / h) > 0.5; };
    auto modelMaterial = [&](const Vec3d& p) { return bore.thread->signedDistance(p - bore.offset) > 0.0; };
    auto at = [&](double r, double angle, double y) {
        return Vec3d(r * std::cos(angle), y, r * std::sin(angle));
    };

    auto pitchRadius = [&](auto material) {
        auto fraction = [&](double r) {
            int in = 0, n = 0;
            for (int k = 0; k < 36; ++k)
                for (int j = 0; j < 240; ++j, ++n)
                    in += material(at(r, 2.0 * M_PI * k / 36.0,
                                      bore.offset[1] + pitch * (4.0 * (j + 0.5) / 240.0 - 2.0)));
            return double(in) / n;
        };
        double lo = bore.thread->minorRadius(), hi = bore.thread->majorRadius();
        for (int i = 0; i < 30; ++i) {
            const double mid = 0.5 * (lo + hi);
            (fraction(mid) < 0.5 ? lo : hi) = mid;
        }
        return 0.5 * (lo + hi);
    };
    const double rModel = pitchRadius(modelMaterial), rIso = pitchRadius(isoMaterial);
    EXPECT_LT(std::abs(rIso - rModel) / h, 0.05) << rIso << " vs " << rModel;

    // Outward from the axis: where material begins on the isosurface and in the model.
    auto crossing = [&](auto material, double angle, double y) {
        double lo = 3.0;
        while (lo < 6.0 && !material(at(lo + 0.01, angle, y))) lo += 0.01;
        double hi = lo + 0.01;
        for (int i = 0; i < 40; ++i) {
            const double mid = 0.5 * (lo + hi);
            (material(at(mid, angle, y)) ? hi : lo) = mid;
        }
        return 0.5 * (lo + hi);
    };
    const double depth = bore.thread->majorRadius() - bore.thread->minorRadius();
    double worst = 0.0;
    int flanks = 0;
    for (int j = 0; j < 40; ++j)
        for (int k = 0; k < 36; ++k) {
            const double y = bore.offset[1] - 2.0 * pitch + 4.0 * pitch * j / 39.0,
                         angle = 2.0 * M_PI * (k + 0.37 * j) / 36.0;
            const double model = crossing(modelMaterial, angle, y);
            if (model < bore.thread->minorRadius() + 0.25 * depth ||
                model > bore.thread->majorRadius() - 0.25 * depth)
                continue;
            worst = std::max(worst, std::abs(crossing(isoMaterial, angle, y) - model) / h);
            ++flanks;
        }
    EXPECT_GT(flanks, 400);
    EXPECT_LT(worst, 0.05);
    std::printf(
        "nut bore: pitch radius %.4f on the isosurface, %.4f in the model (%.4f voxels); flanks within %.4f "
        "voxels on %d rays\n",
        rIso, rModel, std::abs(rIso - rModel) / h, worst, flanks);
}

TEST(SampleModels, BoltThreadFitsTheNut) {
    const Model nut = load("nut.csg"), bolt = load("bolt.csg");
    const Bore bore = boreOf(nut);
    ASSERT_NE(bore.thread, nullptr);
    // bolt.csg is union(head, translate(offset, intersection(thread, tip))).
    const Solid& shaft = *bolt.solid->children.at(1);
    const auto* thread = dynamic_cast<const ScrewThread*>(shaft.children.at(0)->children.at(0)->shape.get());
    ASSERT_NE(thread, nullptr);
    EXPECT_DOUBLE_EQ(thread->pitch(), bore.thread->pitch());
    EXPECT_LT(thread->majorRadius(), bore.thread->majorRadius());
    const double nutVolume = test::isoVolume(*sampleSolid(*nut.solid, at(nut)).density);

    // Screwed in: the shaft's helix in phase with the bore's, the shaft through the whole nut.
    auto overlap = [&](double shift) {
        const double dy = bore.offset[1] - shaft.toParent.offset[1] + shift;
        const SolidPtr both = Solid::operation(
            Solid::Kind::Intersection,
            {Solid::transform(Affine::translation(Vec3d(0.0, dy, 0.0)), 1.0, bolt.solid), nut.solid});
        return test::isoVolume(*sampleSolid(*both, at(nut)).density) / nutVolume;
    };
    EXPECT_LT(overlap(0.0), 1e-4);
    EXPECT_LT(overlap(2.0 * thread->pitch()), 1e-4);
    // Half a pitch out of phase, the crests run into the nut's.
    EXPECT_GT(overlap(0.5 * thread->pitch()), 0.02);
}

// samples/parts: the gear has its 18 teeth out to the tip radius 20 (module 2) and its bore of
// radius 5; the bracket's fillet between its plates has the radius 4 it was given.
TEST(SampleModels, PartsHaveTheirTeethBoreAndFillet) {
    const Model gear = load("parts/gear.csg");
    const Volume g = sampleSolid(*gear.solid, at(gear));
    auto density = [](const Volume& v, const Vec3d& p) {
        return openvdb::tools::BoxSampler::sample(v.density->tree(), p / v.density->voxelSize()[0]);
    };
    int teeth = 0;
    bool wasIn = density(g, {19.0, 0, 0}) > 0.5;
    for (int i = 1; i <= 3600; ++i) {
        const double a = i * M_PI / 1800;
        const bool in = density(g, {19.0 * std::cos(a), 19.0 * std::sin(a), 0}) > 0.5;
        teeth += in && !wasIn;
        wasIn = in;
    }
    EXPECT_EQ(teeth, 18);
    EXPECT_GT(density(g, {19.8, 0, 0}), 0.5);  // a tooth's tip at radius 20, on the x axis
    EXPECT_LT(density(g, {20.3, 0, 0}), 0.5);
    EXPECT_LT(density(g, {4.8, 0, 0}), 0.5);  // the bore
    EXPECT_GT(density(g, {5.3, 0, 0}), 0.5);

    // The plates meet along z at x = -12 (the upright's inner face) and y = 4 (the base's top):
    // the fillet's arc, of radius 4 about (-8, 8), crosses the diagonal at 4 (1 - 1 / sqrt 2).
    const Model bracket = load("parts/bracket.csg");
    const Volume b = sampleSolid(*bracket.solid, at(bracket));
    double lo = 0.0, hi = 4.0;  // along the diagonal from the corner (-12, 4)
    for (int i = 0; i < 40; ++i) {
        const double t = 0.5 * (lo + hi);
        (density(b, {-12 + t, 4 + t, 0}) > 0.5 ? lo : hi) = t;
    }
    EXPECT_NEAR(lo / (1.0 - 1.0 / std::sqrt(2.0)), 4.0, 0.05);
}

}  // namespace
}  // namespace volt::csg
