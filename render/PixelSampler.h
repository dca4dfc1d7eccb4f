#pragma once
// Where a pixel's samples lie.
//
//   const PixelSampler sampler(n);
//   sampler.position(s, [&](int axis) { return uniform01(); }, sx, sy);  // sample s of n, in [0, 1)^2
//
#include <algorithm>
#include <cmath>
#include <numeric>

namespace volt {

// Sample positions within a pixel, each jittered within its own cell of an n x n grid: one in
// each row and each column of that grid (n-rooks), so that an edge near either axis crosses
// them one by one, and when n is a square also one in each stratum of the coarse side x side
// grid (multi-jittered): stratum (i, j) takes column i side + side - 1 - j and row j side + i,
// a rotated lattice (for n = 4, the rotated-grid pattern). Other counts step through the
// columns by a stride prime to n.
class PixelSampler {
public:
    explicit PixelSampler(int n) : n_(n), side_(static_cast<int>(std::lround(std::sqrt(double(n))))) {
        if (side_ * side_ != n) side_ = 0;
        step_ = std::max(1, static_cast<int>(n * 0.618));
        while (std::gcd(step_, n) != 1) ++step_;
    }
    /// Sample s of n; jit(axis) gives its place within its cell, in [0, 1), on axis 0 (x) and 1 (y).
    /// One sample is the pixel center.
    template <typename Jitter>
    void position(int s, Jitter jit, double& sx, double& sy) const {
        if (n_ == 1)
            sx = sy = 0.5;
        else if (side_) {
            const int i = s % side_, j = s / side_;
            sx = (i * side_ + side_ - 1 - j + jit(0)) / n_, sy = (j * side_ + i + jit(1)) / n_;
        } else
            sx = ((s * step_) % n_ + jit(0)) / n_, sy = (s + jit(1)) / n_;
    }

private:
    int n_, side_, step_;
};

}  // namespace volt
