#include "voxelize/Filter.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

namespace volt {
namespace {

// The fraction of a radial kernel k(r) (support R) that lies beyond the plane at distance d from
// its center, by numerical quadrature of its 1D marginal p(x) = int_|x|^R k(r) 2 pi r dr.
double kernelFraction(const std::function<double(double)>& k, double R, double d) {
    auto marginal = [&](double x) {
        const int n = 400;
        double sum = 0.0;
        const double a = std::abs(x), h = (R - a) / n;
        for (int i = 0; i < n; ++i) {
            const double r = a + (i + 0.5) * h;
            sum += k(r) * r * h;
        }
        return sum;
    };
    auto integrate = [&](double from, double to) {
        const int n = 800;
        double sum = 0.0;
        const double h = (to - from) / n;
        for (int i = 0; i < n; ++i) sum += marginal(from + (i + 0.5) * h) * h;
        return sum;
    };
    // Density is the part of the kernel inside the solid, on the far side of the surface.
    return integrate(-R, -d) / integrate(-R, R);
}

TEST(Filter, BoxAndTentProfilesMatchTheirKernels) {
    const double R = 2.0;
    for (double d = -2.0; d <= 2.0; d += 0.25) {
        const Filter box{FilterKind::Box, R}, tent{FilterKind::Tent, R};
        auto uniform = [](double) { return 1.0; };
        auto cone = [R](double r) { return 1.0 - r / R; };
        EXPECT_NEAR(box.density(d), kernelFraction(uniform, R, d), 1e-4) << d;
        EXPECT_NEAR(tent.density(d), kernelFraction(cone, R, d), 1e-4) << d;
    }
}

TEST(Filter, ProfilesAreHalfOnTheSurfaceMonotoneAndContinuousAtTheBand) {
    for (FilterKind kind : {FilterKind::Box, FilterKind::Tent, FilterKind::Gaussian}) {
        const Filter f{kind, 1.5};
        EXPECT_NEAR(f.density(0.0), 0.5, 1e-12);
        EXPECT_NEAR(f.density(1.5 - 1e-9), 0.0, 1e-6);
        EXPECT_NEAR(f.density(-1.5 + 1e-9), 1.0, 1e-6);
        EXPECT_EQ(f.density(1.5), 0.0);
        EXPECT_EQ(f.density(-7.0), 1.0);
        double prev = 1.0;
        for (double d = -1.5; d <= 1.5; d += 0.01) {
            EXPECT_LE(f.density(d), prev + 1e-12);
            EXPECT_NEAR(f.density(d) + f.density(-d), 1.0, 1e-12);  // odd symmetry about 0.5
            prev = f.density(d);
        }
    }
}

TEST(Filter, NamesRoundTripAndUnknownIsAnError) {
    for (const char* name : {"box", "tent", "gaussian"}) {
        const Filter f{filterKindFromString(name), 1.0};
        EXPECT_EQ(f.name(), name);
    }
    EXPECT_THROW(filterKindFromString("lanczos"), std::invalid_argument);
}

}  // namespace
}  // namespace volt
