#include "mesh/EdgeIndex.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace volt {

using openvdb::Vec3d;

namespace {

std::uint64_t pack(long x, long y, long z) {
    constexpr long kBias = 1L << 20;  // 21 bits an axis, wrapping far out (more candidates, never fewer)
    constexpr std::uint64_t kMask = 0x1fffff;
    return (std::uint64_t(x + kBias) & kMask) << 42 | (std::uint64_t(y + kBias) & kMask) << 21 |
           (std::uint64_t(z + kBias) & kMask);
}

}  // namespace

EdgeIndex::EdgeIndex(std::vector<std::pair<Vec3d, Vec3d>> edges, double cell)
    : cell_(cell), edges_(std::move(edges)) {
    for (std::size_t e = 0; e < edges_.size(); ++e) {
        const Vec3d d = edges_[e].second - edges_[e].first;
        const long steps = std::max(1L, long(std::ceil(d.length() / (0.5 * cell_))));
        for (long i = 0; i <= steps; ++i)
            entries_.emplace_back(key(edges_[e].first + d * (double(i) / double(steps))), int(e));
    }
    std::sort(entries_.begin(), entries_.end());
    entries_.erase(std::unique(entries_.begin(), entries_.end()), entries_.end());
}

long EdgeIndex::cellOf(double x) const { return long(std::floor(x / cell_)); }

std::uint64_t EdgeIndex::key(const Vec3d& p) const { return pack(cellOf(p[0]), cellOf(p[1]), cellOf(p[2])); }

void EdgeIndex::near(const Vec3d& p, double reach, std::vector<int>& out) const {
    out.clear();
    if (edges_.empty()) return;
    // Some listed point of such an edge lies within reach + cell / 4 of p.
    const double r = reach + 0.25 * cell_;
    const long lo[3] = {cellOf(p[0] - r), cellOf(p[1] - r), cellOf(p[2] - r)};
    const long hi[3] = {cellOf(p[0] + r), cellOf(p[1] + r), cellOf(p[2] + r)};
    for (long z = lo[2]; z <= hi[2]; ++z)
        for (long y = lo[1]; y <= hi[1]; ++y)
            for (long x = lo[0]; x <= hi[0]; ++x) {
                const std::uint64_t k = pack(x, y, z);
                for (auto it = std::lower_bound(entries_.begin(), entries_.end(), std::make_pair(k, -1));
                     it != entries_.end() && it->first == k; ++it)
                    out.push_back(it->second);
            }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
}

double EdgeIndex::distance(const Vec3d& p, const std::vector<int>& edges) const {
    double best2 = std::numeric_limits<double>::infinity();
    for (int e : edges) {
        const auto& [a, b] = edges_[std::size_t(e)];
        const Vec3d ab = b - a;
        const double length2 = ab.lengthSqr();
        const double s = length2 > 0.0 ? std::clamp((p - a).dot(ab) / length2, 0.0, 1.0) : 0.0;
        best2 = std::min(best2, (p - a - ab * s).lengthSqr());
    }
    return std::sqrt(best2);
}

double EdgeIndex::distance(const Vec3d& p, double reach) const {
    static thread_local std::vector<int> edges;
    near(p, reach, edges);
    const double d = distance(p, edges);
    return d < reach ? d : std::numeric_limits<double>::infinity();
}

}  // namespace volt
