#include "render/Keyframes.h"

#include <algorithm>
#include <cmath>

namespace volt {

Track::Track(std::vector<double> frames, std::vector<std::vector<double>> values, Interpolation interpolation,
             double period)
    : frames_(std::move(frames)), values_(std::move(values)), interpolation_(interpolation) {
    if (!(period > 0.0) || frames_.size() < 2) return;
    // The keys with their neighbours across the seam: the last one a period before the first,
    // and the first two a period after, so that every key the frames reach has both neighbours.
    period_ = period;
    const std::size_t n = frames_.size();
    std::vector<double> f{frames_[n - 1] - period};
    std::vector<std::vector<double>> v{values_[n - 1]};
    f.insert(f.end(), frames_.begin(), frames_.end());
    v.insert(v.end(), values_.begin(), values_.end());
    f.push_back(frames_[0] + period), v.push_back(values_[0]);
    f.push_back(frames_[1] + period), v.push_back(values_[1]);
    frames_ = std::move(f), values_ = std::move(v);
}

double Track::wrapped(double frame) const {
    if (period_ == 0.0) return frame;
    const double first = frames_[1], k = std::floor((frame - first) / period_);
    return frame - k * period_;
}

std::size_t Track::interval(double frame, double& s) const {
    const auto it = std::upper_bound(frames_.begin(), frames_.end(), frame);
    const std::size_t i =
        std::min<std::size_t>(std::max<std::ptrdiff_t>(it - frames_.begin(), 1), frames_.size() - 1) - 1;
    s = (frame - frames_[i]) / (frames_[i + 1] - frames_[i]);
    return i;
}

double Track::tangent(std::size_t i, std::size_t c) const {
    const std::size_t a = i == 0 ? 0 : i - 1, b = std::min(i + 1, frames_.size() - 1);
    return (values_[b][c] - values_[a][c]) / (frames_[b] - frames_[a]);
}

std::vector<double> Track::at(double frame) const {
    frame = wrapped(frame);
    if (frames_.size() == 1 || frame <= frames_.front()) return values_.front();
    if (frame >= frames_.back()) return values_.back();
    double s;
    const std::size_t i = interval(frame, s);
    const double h = frames_[i + 1] - frames_[i];
    std::vector<double> out(values_[i].size());
    for (std::size_t c = 0; c < out.size(); ++c) {
        const double p0 = values_[i][c], p1 = values_[i + 1][c];
        if (interpolation_ == Interpolation::Linear) {
            out[c] = p0 + (p1 - p0) * s;
        } else {  // cubic Hermite basis
            const double s2 = s * s, s3 = s2 * s;
            out[c] = (2 * s3 - 3 * s2 + 1) * p0 + (s3 - 2 * s2 + s) * h * tangent(i, c) +
                     (-2 * s3 + 3 * s2) * p1 + (s3 - s2) * h * tangent(i + 1, c);
        }
    }
    return out;
}

std::vector<double> Track::derivative(double frame) const {
    frame = wrapped(frame);
    std::vector<double> out(values_.front().size(), 0.0);
    if (frames_.size() == 1 || frame < frames_.front() || frame > frames_.back()) return out;
    double s;
    const std::size_t i = interval(frame, s);
    const double h = frames_[i + 1] - frames_[i];
    for (std::size_t c = 0; c < out.size(); ++c) {
        const double p0 = values_[i][c], p1 = values_[i + 1][c];
        if (interpolation_ == Interpolation::Linear) {
            out[c] = (p1 - p0) / h;
        } else {  // d/ds of the basis, over h
            const double s2 = s * s;
            out[c] = ((6 * s2 - 6 * s) * p0 + (3 * s2 - 4 * s + 1) * h * tangent(i, c) +
                      (-6 * s2 + 6 * s) * p1 + (3 * s2 - 2 * s) * h * tangent(i + 1, c)) /
                     h;
        }
    }
    return out;
}

}  // namespace volt
