#include "render/TransferFunction.h"

#include "util/InputChecks.h"
#include "util/TextCursor.h"
#include "util/WholeFile.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace volt {

TransferFunction::TransferFunction(std::vector<TransferPoint> points) : points_(std::move(points)) {
    if (points_.empty()) throw std::invalid_argument("a transfer function needs at least one point");
    for (std::size_t i = 0; i < points_.size(); ++i) {
        if (i > 0 && !(points_[i].value > points_[i - 1].value))
            throw std::invalid_argument("transfer function values must increase (" +
                                        shortNumber(points_[i - 1].value) + " then " +
                                        shortNumber(points_[i].value) + ")");
        if (!(points_[i].alpha >= 0.0 && points_[i].alpha <= 1.0))
            throw std::invalid_argument("transfer function alpha " + shortNumber(points_[i].alpha) +
                                        " is not in [0, 1]");
        if (!std::isfinite(points_[i].value) || !allFinite(points_[i].color))
            throw std::invalid_argument("transfer function values and colors must be finite numbers");
        if (points_[i].color[0] < 0.0 || points_[i].color[1] < 0.0 || points_[i].color[2] < 0.0)
            throw std::invalid_argument("transfer function colors must not be negative");
    }
}

TransferFunction TransferFunction::ramp(double lo, double hi, double alpha) {
    if (!(hi > lo)) hi = lo + 1.0;
    return TransferFunction({{lo, Vec3(0.0), 0.0}, {hi, Vec3(1.0), alpha}});
}

namespace {
[[noreturn]] void raiseTransferError(const std::string& message) { throw std::runtime_error(message); }
}  // namespace

TransferFunction TransferFunction::load(const std::filesystem::path& path) {
    const std::string text = readWholeFile(path, raiseTransferError);
    TextCursor in(text, path.string(), '#', raiseTransferError);
    std::vector<TransferPoint> points;
    while (!in.atEnd()) {
        TransferPoint p;
        p.value = in.number("a value");
        if (!points.empty() && !(p.value > points.back().value))
            in.fail("values must increase (" + shortNumber(points.back().value) + " then " + shortNumber(p.value) +
                    ")");
        for (int c = 0; c < 3; ++c) {
            p.color[c] = in.numberOnLine(c == 0 ? "a red" : c == 1 ? "a green" : "a blue");
            if (p.color[c] < 0.0) in.fail("a color component must not be negative");
        }
        p.alpha = in.numberOnLine("an alpha");
        if (!(p.alpha >= 0.0 && p.alpha <= 1.0)) in.fail("alpha " + shortNumber(p.alpha) + " is not in [0, 1]");
        if (in.moreOnLine()) in.wordOnLine(), in.fail("expected 'value r g b alpha', found more on the line");
        points.push_back(p);
    }
    if (points.empty()) throw std::runtime_error(path.string() + ": no points (a line is 'value r g b alpha')");
    return TransferFunction(std::move(points));
}

std::size_t TransferFunction::locate(double value, double& w) const {
    if (points_.size() == 1 || value <= points_.front().value) return w = 0.0, 0;
    if (value >= points_.back().value) return w = 1.0, points_.size() - 2;
    std::size_t i = 0;
    while (points_[i + 1].value < value) ++i;
    w = (value - points_[i].value) / (points_[i + 1].value - points_[i].value);
    return i;
}

Vec3 TransferFunction::color(double value) const {
    double w;
    const std::size_t i = locate(value, w);
    if (points_.size() == 1) return points_[0].color;
    return points_[i].color * (1.0 - w) + points_[i + 1].color * w;
}

double TransferFunction::alpha(double value) const {
    double w;
    const std::size_t i = locate(value, w);
    if (points_.size() == 1) return points_[0].alpha;
    return points_[i].alpha * (1.0 - w) + points_[i + 1].alpha * w;
}

double TransferFunction::alphaAndColor(double value, Vec3& color) const {
    if (points_.size() == 1) return color = points_[0].color, points_[0].alpha;
    double w;
    const std::size_t i = locate(value, w);
    color = points_[i].color * (1.0 - w) + points_[i + 1].color * w;
    return points_[i].alpha * (1.0 - w) + points_[i + 1].alpha * w;
}

double TransferFunction::maxAlpha(double lo, double hi) const {
    double best = std::max(alpha(lo), alpha(hi));
    for (const TransferPoint& p : points_)
        if (p.value > lo && p.value < hi) best = std::max(best, p.alpha);
    return best;
}

}  // namespace volt
