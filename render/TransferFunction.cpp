#include "render/TransferFunction.h"

#include "util/ColorSpace.h"
#include "util/InputChecks.h"
#include "util/TextCursor.h"
#include "util/WholeFile.h"

#include <algorithm>
#include <cmath>
#include <limits>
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
    const double infinity = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < points_.size(); ++i) {
        if (points_[i].alpha > 0.0) continue;
        const double lo = points_[i].value;
        if (i > 0 && points_[i - 1].alpha <= 0.0) {
            clearRuns_.back()[1] = lo;  // the run goes on
        } else {
            clearRuns_.push_back({i == 0 ? -infinity : lo, lo});
        }
    }
    if (points_.back().alpha <= 0.0) clearRuns_.back()[1] = infinity;
    const std::size_t rows = std::max<std::size_t>(kBatch, points_.size());
    for (std::vector<double>& c : columns_) c.resize(rows);
    for (std::size_t i = 0; i < rows; ++i) {
        const TransferPoint& p = points_[std::min(i, points_.size() - 1)];
        columns_[0][i] = p.value, columns_[1][i] = p.color[0], columns_[2][i] = p.color[1];
        columns_[3][i] = p.color[2], columns_[4][i] = p.alpha;
    }
}

TransferFunction TransferFunction::ramp(double lo, double hi, double alpha) {
    if (!(hi > lo)) hi = lo + 1.0;
    return TransferFunction({{lo, Vec3(0.0), 0.0}, {hi, Vec3(1.0), alpha}});
}

namespace {

// Each map sampled at 17 evenly spaced points, as sRGB (viridis and magma are van der Walt and
// Smith's, released to the public domain; bone and hot the classic ones); made linear when used.
struct NamedMap {
    const char* name;
    float srgb[17][3];
};
const NamedMap kMaps[] = {
    {"grey", {{0, 0, 0}, {1, 1, 1}}},  // black to white, two points: the default ramp
    {"viridis", {{0.2670, 0.0049, 0.3294}, {0.2823, 0.0950, 0.4173}, {0.2788, 0.1755, 0.4834}, {0.2590, 0.2515, 0.5247}, {0.2297, 0.3224, 0.5457}, {0.1994, 0.3876, 0.5546}, {0.1727, 0.4488, 0.5579}, {0.1490, 0.5081, 0.5573}, {0.1276, 0.5669, 0.5506}, {0.1206, 0.6258, 0.5335}, {0.1579, 0.6838, 0.5017}, {0.2461, 0.7389, 0.4520}, {0.3692, 0.7889, 0.3829}, {0.5160, 0.8312, 0.2943}, {0.6785, 0.8637, 0.1895}, {0.8456, 0.8873, 0.0997}, {0.9932, 0.9062, 0.1439}}},
    {"magma", {{0.0015, 0.0005, 0.0139}, {0.0396, 0.0311, 0.1335}, {0.1131, 0.0655, 0.2768}, {0.2117, 0.0620, 0.4186}, {0.3167, 0.0717, 0.4854}, {0.4147, 0.1104, 0.5047}, {0.5128, 0.1482, 0.5076}, {0.6136, 0.1818, 0.4985}, {0.7164, 0.2150, 0.4753}, {0.8169, 0.2559, 0.4365}, {0.9043, 0.3196, 0.3881}, {0.9609, 0.4183, 0.3596}, {0.9867, 0.5356, 0.3822}, {0.9961, 0.6537, 0.4462}, {0.9969, 0.7696, 0.5349}, {0.9924, 0.8843, 0.6401}, {0.9871, 0.9914, 0.7495}}},
    {"bone", {{0.0000, 0.0000, 0.0000}, {0.0549, 0.0549, 0.0764}, {0.1098, 0.1098, 0.1528}, {0.1647, 0.1647, 0.2292}, {0.2196, 0.2196, 0.3055}, {0.2745, 0.2745, 0.3819}, {0.3294, 0.3331, 0.4544}, {0.3843, 0.4086, 0.5093}, {0.4392, 0.4841, 0.5642}, {0.4941, 0.5596, 0.6191}, {0.5490, 0.6351, 0.6740}, {0.6039, 0.7106, 0.7289}, {0.6622, 0.7838, 0.7838}, {0.7480, 0.8387, 0.8387}, {0.8338, 0.8936, 0.8936}, {0.9196, 0.9485, 0.9485}, {1.0000, 1.0000, 1.0000}}},
    {"hot", {{0.0416, 0.0000, 0.0000}, {0.2063, 0.0000, 0.0000}, {0.3710, 0.0000, 0.0000}, {0.5358, 0.0000, 0.0000}, {0.7005, 0.0000, 0.0000}, {0.8652, 0.0000, 0.0000}, {1.0000, 0.0299, 0.0000}, {1.0000, 0.1946, 0.0000}, {1.0000, 0.3593, 0.0000}, {1.0000, 0.5240, 0.0000}, {1.0000, 0.6887, 0.0000}, {1.0000, 0.8534, 0.0000}, {1.0000, 1.0000, 0.0272}, {1.0000, 1.0000, 0.2743}, {1.0000, 1.0000, 0.5213}, {1.0000, 1.0000, 0.7684}, {1.0000, 1.0000, 1.0000}}},
};
constexpr int kMapPoints = 17;

}  // namespace

std::vector<std::string> TransferFunction::colorMaps() {
    std::vector<std::string> names;
    for (const NamedMap& m : kMaps) names.push_back(m.name);
    return names;
}

TransferFunction TransferFunction::colorMap(const std::string& name, double lo, double hi, double alpha0,
                                            double alpha1) {
    const NamedMap* map = nullptr;
    for (const NamedMap& m : kMaps)
        if (name == m.name) map = &m;
    if (!map) {
        std::string names;
        for (const NamedMap& m : kMaps) names += (names.empty() ? "" : ", ") + std::string(m.name);
        throw std::invalid_argument("no color map '" + name + "' (" + names + ")");
    }
    if (!(hi > lo) || !std::isfinite(lo) || !std::isfinite(hi))
        throw std::invalid_argument("a color map's range must be two finite values, the first below the second");
    const int n = std::string(map->name) == "grey" ? 2 : kMapPoints;
    std::vector<TransferPoint> points;
    for (int i = 0; i < n; ++i) {
        const double s = double(i) / (n - 1);
        const Vec3 c(srgbToLinear(map->srgb[i][0]), srgbToLinear(map->srgb[i][1]), srgbToLinear(map->srgb[i][2]));
        points.push_back({lo + s * (hi - lo), c, alpha0 + s * (alpha1 - alpha0)});
    }
    return TransferFunction(std::move(points));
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

void TransferFunction::alphaAndColors(CpuPath path, const float (&values)[kBatch], int count,
                                      float (&alpha)[kBatch], double (&color)[3][kBatch]) const {
    if (path == CpuPath::Avx512 && points_.size() > 1) return alphaAndColorsInLanes(values, count, alpha, color);
    for (int k = 0; k < count; ++k) {
        Vec3 c;
        alpha[k] = static_cast<float>(alphaAndColor(values[k], c));
        for (int a = 0; a < 3; ++a) color[a][k] = c[a];
    }
}

int TransferFunction::clearRunOf(double v) const {
    for (std::size_t r = 0; r < clearRuns_.size(); ++r)
        if (clearRuns_[r][0] <= v && v <= clearRuns_[r][1]) return static_cast<int>(r);
    return -1;
}

bool TransferFunction::clear(double lo, double hi) const {
    // Between two points the opacity is linear and never negative: zero throughout a stretch only
    // within one run of points that are all zero (or past an end point that is).
    const int a = clearRunOf(lo), b = clearRunOf(hi);
    return a >= 0 && b >= 0 && (a == b || lo > hi);
}

}  // namespace volt
