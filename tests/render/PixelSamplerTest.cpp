// Pixel sample patterns: n-rooks for every count, stratified as well for square counts.
#include "render/PixelSampler.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>
#include <utility>

using volt::PixelSampler;

TEST(PixelSampler, OneSampleInEachRowAndColumnAndStratum) {
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int n = 2; n <= 64; ++n) {
        const PixelSampler sampler(n);
        const int side = static_cast<int>(std::lround(std::sqrt(double(n))));
        const bool square = side * side == n;
        std::set<int> columns, rows;
        std::set<std::pair<int, int>> strata;
        for (int s = 0; s < n; ++s) {
            double x, y;
            sampler.position(
                s, [&](int) { return u(rng); }, x, y);
            ASSERT_GE(x, 0.0);
            ASSERT_LT(x, 1.0);
            ASSERT_GE(y, 0.0);
            ASSERT_LT(y, 1.0);
            columns.insert(int(x * n)), rows.insert(int(y * n));
            strata.insert({int(x * side), int(y * side)});
        }
        EXPECT_EQ(int(columns.size()), n) << n << " samples";
        EXPECT_EQ(int(rows.size()), n) << n << " samples";
        if (square) {
            EXPECT_EQ(int(strata.size()), n) << n << " samples";
        }
    }
}

TEST(PixelSampler, FourSamplesAreTheRotatedGrid) {
    // Unjittered (each in the middle of its cell): the rotated-grid pattern, a square turned by
    // atan(1/2) whose samples are all distinct on both axes and both diagonals.
    const PixelSampler sampler(4);
    std::set<std::pair<double, double>> got,
        want = {{3 / 8.0, 1 / 8.0}, {7 / 8.0, 3 / 8.0}, {1 / 8.0, 5 / 8.0}, {5 / 8.0, 7 / 8.0}};
    std::set<double> diagonals, antidiagonals;
    for (int s = 0; s < 4; ++s) {
        double x, y;
        sampler.position(
            s, [](int) { return 0.5; }, x, y);
        got.insert({x, y});
        diagonals.insert(x - y), antidiagonals.insert(x + y);
    }
    EXPECT_EQ(got, want);
    EXPECT_EQ(diagonals.size(), 4u);
    EXPECT_EQ(antidiagonals.size(), 4u);
}

TEST(PixelSampler, OneSampleIsTheCenter) {
    double x, y;
    PixelSampler(1).position(
        0, [](int) { return 0.9; }, x, y);
    EXPECT_EQ(x, 0.5);
    EXPECT_EQ(y, 0.5);
}
