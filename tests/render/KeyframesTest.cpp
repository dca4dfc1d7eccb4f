// Keyframe interpolation against closed forms: a track passes through its keys, linear keys give
// linear values in both interpolations, the smooth track is the Hermite cubic with Catmull-Rom
// tangents and has one derivative at each key, values hold outside the keys.
#include "render/Keyframes.h"

#include <gtest/gtest.h>

#include <cmath>

namespace volt {
namespace {

using I = Track::Interpolation;

TEST(Keyframes, ATrackPassesThroughItsKeys) {
    const std::vector<double> frames{0, 7, 10, 31};
    const std::vector<std::vector<double>> values{{1, -2, 3}, {5, 0, 0}, {-4, 8, 2}, {0, 0, 9}};
    for (const I mode : {I::Smooth, I::Linear}) {
        const Track t(frames, values, mode);
        for (std::size_t k = 0; k < frames.size(); ++k)
            for (int c = 0; c < 3; ++c) EXPECT_NEAR(t.at(frames[k])[c], values[k][c], 1e-12) << k << " " << c;
    }
}

TEST(Keyframes, LinearKeysGiveLinearValues) {
    // Values on the line 3 + 2 f at unevenly spaced frames: both interpolations follow the line.
    const std::vector<double> frames{0, 1, 5, 6, 20};
    std::vector<std::vector<double>> values;
    for (double f : frames) values.push_back({3 + 2 * f});
    for (const I mode : {I::Smooth, I::Linear}) {
        const Track t(frames, values, mode);
        for (double f = 0; f <= 20; f += 0.37) {
            EXPECT_NEAR(t.at(f)[0], 3 + 2 * f, 1e-12) << f;
            EXPECT_NEAR(t.derivative(f)[0], 2.0, 1e-12) << f;
        }
    }
}

TEST(Keyframes, SmoothIsTheHermiteCubicWithCatmullRomTangents) {
    // Keys 0, 1, 0 at frames 0, 1, 2: tangents 1, 0, -1. At f = 0.5 the Hermite basis gives
    // 0.125 * 1 + 0.5 * 1 = 0.625; linear gives 0.5.
    const Track smooth({0, 1, 2}, {{0}, {1}, {0}}, I::Smooth), linear({0, 1, 2}, {{0}, {1}, {0}}, I::Linear);
    EXPECT_NEAR(smooth.at(0.5)[0], 0.625, 1e-12);
    EXPECT_NEAR(smooth.at(1.5)[0], 0.625, 1e-12);
    EXPECT_NEAR(linear.at(0.5)[0], 0.5, 1e-12);
    EXPECT_NEAR(smooth.derivative(0.0)[0], 1.0, 1e-12);
    EXPECT_NEAR(smooth.derivative(1.0)[0], 0.0, 1e-12);
}

TEST(Keyframes, SmoothHasOneDerivativeAtEachKey) {
    const Track t({0, 3, 4, 10}, {{0}, {5}, {-1}, {2}}, I::Smooth);
    for (double key : {3.0, 4.0}) {
        const double e = 1e-6;
        const double left = (t.at(key)[0] - t.at(key - e)[0]) / e,
                     right = (t.at(key + e)[0] - t.at(key)[0]) / e;
        EXPECT_NEAR(left, right, 1e-4) << key;
        EXPECT_NEAR(t.derivative(key - e)[0], t.derivative(key + e)[0], 1e-4) << key;
    }
    // Catmull-Rom over uneven spacing: the tangent at frame 3 is (-1 - 0) / (4 - 0).
    EXPECT_NEAR(t.derivative(3.0)[0], -0.25, 1e-9);
}

TEST(Keyframes, ValuesHoldOutsideTheKeys) {
    const Track t({5, 9}, {{1, 2}, {3, 4}}, I::Smooth);
    EXPECT_EQ(t.at(0), (std::vector<double>{1, 2}));
    EXPECT_EQ(t.at(12), (std::vector<double>{3, 4}));
    EXPECT_EQ(t.derivative(2), (std::vector<double>{0, 0}));
    const Track one({4}, {{7}}, I::Linear);
    EXPECT_EQ(one.at(0)[0], 7.0);
    EXPECT_EQ(one.at(40)[0], 7.0);
}

}  // namespace
}  // namespace volt
