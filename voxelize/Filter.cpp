#include "voxelize/Filter.h"

#include <cmath>
#include <stdexcept>

namespace volt {

double Filter::density(double d) const {
    if (d <= -radius) return 1.0;
    if (d >= radius) return 0.0;
    switch (kind) {
    case FilterKind::Box: {
        const double t = d / radius;
        return (1.0 - t) * (1.0 - t) * (2.0 + t) * 0.25;
    }
    case FilterKind::Tent: {
        const double u = std::abs(d) / radius;
        const double outside = 0.5 * (1.0 - 2.0 * u + 2.0 * u * u * u - u * u * u * u);
        return d >= 0.0 ? outside : 1.0 - outside;
    }
    case FilterKind::Gaussian: {
        const double s = 0.5 * radius * std::sqrt(2.0);
        return 0.5 - 0.5 * std::erf(d / s) / std::erf(radius / s);
    }
    }
    return 0.0;
}

std::string Filter::name() const {
    switch (kind) {
    case FilterKind::Box: return "box";
    case FilterKind::Tent: return "tent";
    case FilterKind::Gaussian: return "gaussian";
    }
    return "?";
}

FilterKind filterKindFromString(const std::string& name) {
    if (name == "box") return FilterKind::Box;
    if (name == "tent") return FilterKind::Tent;
    if (name == "gaussian") return FilterKind::Gaussian;
    throw std::invalid_argument("unknown filter '" + name + "' (expected box, tent or gaussian)");
}

}  // namespace volt
