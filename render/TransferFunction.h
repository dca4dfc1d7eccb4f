#pragma once
// A transfer function: color and opacity as piecewise-linear functions of a volume's value,
// constant beyond its first and last points. Opacity is per voxel of path length: a sample
// `step` voxels long keeps 1 - (1 - alpha)^step of the light.
//
//   volt::TransferFunction tf({{0, {0, 0, 0}, 0}, {120, {1, 0.8, 0.6}, 0.05}, {255, {1, 1, 1}, 0.3}});
//   volt::Vec3 c = tf.color(v); double a = tf.alpha(v);
//   tf.alphaAndColors(values, 16, alphas, colors);          // a batch, in lanes where they pay

#include "render/Ray.h"
#include "util/CpuPath.h"

#include <array>
#include <filesystem>
#include <string>
#include <vector>

namespace volt {

struct TransferPoint {
    double value;
    Vec3 color;
    double alpha;
};

class TransferFunction {
public:
    TransferFunction() = default;
    /// Points in increasing value; throws std::invalid_argument otherwise, or when empty, or when an
    /// alpha is outside [0, 1] or a color component negative.
    explicit TransferFunction(std::vector<TransferPoint> points);
    /// A grey ramp from black and transparent at lo to white and opacity `alpha` at hi: the data's
    /// lowest values show what lies behind (a scan's air, not its box).
    static TransferFunction ramp(double lo, double hi, double alpha);
    /// A named color map ("grey", "viridis", "magma", "bone", "hot") over [lo, hi], its opacity
    /// rising linearly from alpha0 at lo to alpha1 at hi, constant beyond. Throws
    /// std::invalid_argument for another name (listing them), lo >= hi or an alpha outside [0, 1].
    static TransferFunction colorMap(const std::string& name, double lo, double hi, double alpha0, double alpha1);
    /// The color maps' names, for errors and the docs.
    static std::vector<std::string> colorMaps();
    /// A text file of lines "value r g b alpha" ('#' starts a comment). Throws std::runtime_error
    /// "path:line:col: reason" for a word where a number belongs, a number out of its domain, or a
    /// line too short or too long.
    static TransferFunction load(const std::filesystem::path& path);

    Vec3 color(double value) const;
    double alpha(double value) const;
    /// Both at once, the segment found once: the opacity, and the color in `color`.
    double alphaAndColor(double value, Vec3& color) const;
    /// alphaAndColor() for the first count of a batch of values: the opacities in single
    /// precision, the colors a component a row. In AVX-512 lanes on that path
    /// (render/BatchLanes.cpp), the same bits on every path; entries past count are anything.
    static constexpr int kBatch = 16;
    void alphaAndColors(CpuPath path, const float (&values)[kBatch], int count, float (&alpha)[kBatch],
                        double (&color)[3][kBatch]) const;
    void alphaAndColors(const float (&values)[kBatch], int count, float (&alpha)[kBatch],
                        double (&color)[3][kBatch]) const {
        alphaAndColors(cpuPath(), values, count, alpha, color);
    }
    /// Whether the opacity is zero throughout [lo, hi] (at both ends where lo > hi): a region
    /// with values there is clear. A few compares, where a search of the points was a tenth of a
    /// composite render's time.
    bool clear(double lo, double hi) const;
    bool empty() const { return points_.empty(); }

private:
    // The segment holding value and the weight of its upper end.
    std::size_t locate(double value, double& w) const;
    /// The run of clear values holding v (index into clearRuns_), or -1.
    int clearRunOf(double v) const;
    void alphaAndColorsInLanes(const float* values, int count, float* alpha, double (&color)[3][kBatch]) const;
    std::vector<TransferPoint> points_;
    /// The maximal runs of values [lo, hi] where the opacity is zero, in increasing order.
    std::vector<std::array<double, 2>> clearRuns_;
    /// The points' values, colors and opacities, one column each (value, r, g, b, alpha), for
    /// the lanes to look up: at least kBatch entries a column, past the points padded with
    /// the last.
    std::array<std::vector<double>, 5> columns_;
};

}  // namespace volt
