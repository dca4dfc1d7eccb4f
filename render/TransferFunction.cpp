#include "render/TransferFunction.h"

#include "util/InputChecks.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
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
    }
}

TransferFunction TransferFunction::ramp(double lo, double hi, double alpha) {
    if (!(hi > lo)) hi = lo + 1.0;
    return TransferFunction({{lo, Vec3(0.0), 0.0}, {hi, Vec3(1.0), alpha}});
}

TransferFunction TransferFunction::load(const std::filesystem::path& path) {
    std::ifstream in(path);
    if (!in) throw std::runtime_error(path.string() + ": cannot open the transfer function");
    std::vector<TransferPoint> points;
    int lineNo = 0;
    for (std::string line; std::getline(in, line);) {
        ++lineNo;
        line = line.substr(0, line.find('#'));
        std::istringstream fields(line);
        TransferPoint p;
        if (!(fields >> p.value)) continue;  // blank or comment
        if (!(fields >> p.color[0] >> p.color[1] >> p.color[2] >> p.alpha) || !(fields >> std::ws).eof())
            throw std::runtime_error(path.string() + ":" + std::to_string(lineNo) +
                                     ": expected 'value r g b alpha'");
        points.push_back(p);
    }
    try {
        return TransferFunction(std::move(points));
    } catch (const std::invalid_argument& e) {
        throw std::runtime_error(path.string() + ": " + e.what());
    }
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

double TransferFunction::maxAlpha(double lo, double hi) const {
    double best = std::max(alpha(lo), alpha(hi));
    for (const TransferPoint& p : points_)
        if (p.value > lo && p.value < hi) best = std::max(best, p.alpha);
    return best;
}

}  // namespace volt
