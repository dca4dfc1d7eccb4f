#include "voxelize/ScrewThread.h"

#include "util/InputChecks.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace volt {

using openvdb::Vec2d;
using openvdb::Vec3d;

ScrewThread::ScrewThread(double radius, double pitch, double height, std::optional<double> depth)
    : major_(radius), pitch_(pitch), halfHeight_(0.5 * height), depth_(depth.value_or(0.625 * 0.866025 * pitch)) {
    if (!(radius > 0.0) || !(pitch > 0.0) || !(height > 0.0))
        throw std::invalid_argument("radius, pitch and height must be positive");
    if (depth) requirePositive(*depth, "depth");
    if (depth_ >= radius) throw std::invalid_argument("the thread is deeper than its radius");
    flank_ = depth_ / std::sqrt(3.0);  // 30 degrees from the radial direction
    const double flats = pitch_ - 2.0 * flank_;
    if (flats <= 0.0)
        throw std::invalid_argument("the thread is too deep for 60-degree flanks at this pitch");
    crest_ = flats / 3.0;
    rootHalf_ = flats / 3.0;  // root flat 2/3 of the flats, split around the period's start
}

double ScrewThread::signedDistance(const Vec3d& p) const {
    const double rho = std::hypot(p[0], p[2]);
    const double theta = std::atan2(p[2], p[0]);
    // The phase along the axis: the profile repeats every pitch and rises one pitch a turn.
    const double s = p[1] - pitch_ * theta / (2.0 * M_PI);
    const double local = s - pitch_ * std::floor(s / pitch_);
    const double r = major_ - depth_, R = major_;
    // One period of the profile in (axial, radial) coordinates, from root-flat middle to the next.
    const double y1 = rootHalf_, y2 = y1 + flank_, y3 = y2 + crest_, y4 = y3 + flank_;
    const Vec2d pts[6] = {{0.0, r}, {y1, r}, {y2, R}, {y3, R}, {y4, r}, {pitch_, r}};
    const Vec2d q(local, rho);
    double d = std::numeric_limits<double>::infinity();
    for (int shift = -1; shift <= 1; ++shift)
        for (int i = 0; i < 5; ++i) {
            const Vec2d a = pts[i] + Vec2d(shift * pitch_, 0.0), b = pts[i + 1] + Vec2d(shift * pitch_, 0.0);
            const Vec2d ab = b - a, aq = q - a;
            const double t = std::clamp(aq.dot(ab) / ab.dot(ab), 0.0, 1.0);
            d = std::min(d, (aq - ab * t).length());
        }
    double surface;  // the profile's radius at this phase
    if (local < y1 || local >= y4)
        surface = r;
    else if (local < y2)
        surface = r + depth_ * (local - y1) / flank_;
    else if (local < y3)
        surface = R;
    else
        surface = R - depth_ * (local - y3) / flank_;
    const double dThread = rho < surface ? -d : d;
    return std::max(dThread, std::abs(p[1]) - halfHeight_);
}

openvdb::BBoxd ScrewThread::boundsWS() const {
    return {Vec3d(-major_, -halfHeight_, -major_), Vec3d(major_, halfHeight_, major_)};
}

}  // namespace volt
