#include "mesh/Rims.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_sort.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>

namespace volt {

using openvdb::Vec3d;

namespace {

// Segments are found by the cells of a uniform grid that points sampled along them fall in.
class SegmentGrid {
public:
    SegmentGrid(const std::vector<RimSegment>& segments, const Vec3d& origin, double cell)
        : origin_(origin), cell_(cell) {
        for (std::size_t s = 0; s < segments.size(); ++s)
            samples(segments[s], [&](std::uint64_t key) { entries_.emplace_back(key, static_cast<int>(s)); });
        tbb::parallel_sort(entries_.begin(), entries_.end());
        entries_.erase(std::unique(entries_.begin(), entries_.end()), entries_.end());
    }

    /// Every segment with a sample in a cell next to one of s's samples (those within a cell of s).
    void candidates(const RimSegment& s, std::vector<int>& out) const {
        out.clear();
        samples(s, [&](std::uint64_t key) {
            for (int dz = -1; dz <= 1; ++dz)
                for (int dy = -1; dy <= 1; ++dy)
                    for (int dx = -1; dx <= 1; ++dx) {
                        const std::uint64_t k = key + pack(dx, dy, dz) - pack(0, 0, 0);
                        auto it = std::lower_bound(entries_.begin(), entries_.end(), std::make_pair(k, -1));
                        for (; it != entries_.end() && it->first == k; ++it) out.push_back(it->second);
                    }
        });
        std::sort(out.begin(), out.end());
        out.erase(std::unique(out.begin(), out.end()), out.end());
    }

private:
    static std::uint64_t pack(long x, long y, long z) {
        constexpr long kBias = 1L << 20;  // 21 bits an axis
        return (std::uint64_t(x + kBias) << 42) | (std::uint64_t(y + kBias) << 21) | std::uint64_t(z + kBias);
    }
    // Calls f with the cell key of points every half cell along s, its ends included.
    template <typename F>
    void samples(const RimSegment& s, F f) const {
        const Vec3d d = s.b - s.a;
        const long steps = std::max(1L, static_cast<long>(std::ceil(d.length() / (0.5 * cell_))));
        std::uint64_t last = ~std::uint64_t(0);
        for (long i = 0; i <= steps; ++i) {
            const Vec3d p = (s.a + d * (double(i) / double(steps)) - origin_) / cell_;
            const std::uint64_t key =
                pack(long(std::floor(p[0])), long(std::floor(p[1])), long(std::floor(p[2])));
            if (key != last) f(key);
            last = key;
        }
    }

    Vec3d origin_;
    double cell_;
    std::vector<std::pair<std::uint64_t, int>> entries_;  ///< (cell, segment), sorted
};

}  // namespace

std::vector<char> uncancelledRims(const std::vector<RimSegment>& segments, double tolerance,
                                  std::vector<std::vector<int>>* cancelling) {
    std::vector<char> real(segments.size(), 1);
    if (cancelling) cancelling->assign(segments.size(), {});
    if (segments.empty()) return real;
    // Cells of about two typical segment lengths, but within the 21 bits an axis of a key
    // (counted from the box's corner).
    std::vector<double> lengths(segments.size());
    openvdb::BBoxd box;
    for (std::size_t s = 0; s < segments.size(); ++s) {
        lengths[s] = (segments[s].b - segments[s].a).length();
        box.expand(segments[s].a), box.expand(segments[s].b);
    }
    std::nth_element(lengths.begin(), lengths.begin() + lengths.size() / 2, lengths.end());
    const double extent = std::max({box.extents()[0], box.extents()[1], box.extents()[2], 4.0 * tolerance});
    const double cell = std::max({2.0 * lengths[lengths.size() / 2], 4.0 * tolerance, extent / 1e5});
    const SegmentGrid grid(segments, box.min(), cell);

    tbb::parallel_for(
        tbb::blocked_range<std::size_t>(0, segments.size()), [&](const tbb::blocked_range<std::size_t>& r) {
            std::vector<int> near;
            std::vector<std::pair<double, int>> events;  // (t, change of the sum from there on)
            for (std::size_t s = r.begin(); s != r.end(); ++s) {
                const RimSegment& e = segments[s];
                const Vec3d d = e.b - e.a;
                const double length2 = d.lengthSqr();
                if (!(length2 > 0.0)) continue;
                const double tol2 = tolerance * tolerance;
                // Off e's line by at most the tolerance, and by a quarter of e's length: a seam
                // lies on its partner, while the edges of a jagged rim of short edges (a scan's,
                // finer than the tolerance) run near each other at angles.
                const double offTol2 = std::min(tol2, 0.0625 * length2);
                auto offLine2 = [&](const Vec3d& p) { return (p - e.a).cross(d).lengthSqr() / length2; };
                grid.candidates(e, near);
                events.clear();
                for (int o : near) {
                    if (std::size_t(o) == s) continue;
                    const RimSegment& f = segments[o];
                    if (offLine2(f.a) > offTol2 || offLine2(f.b) > offTol2) continue;
                    double t0 = (f.a - e.a).dot(d) / length2, t1 = (f.b - e.a).dot(d) / length2;
                    int w = f.net;
                    if (t0 > t1) std::swap(t0, t1), w = -w;
                    t0 = std::max(t0, 0.0), t1 = std::min(t1, 1.0);
                    if (t1 <= t0) continue;
                    events.emplace_back(t0, w), events.emplace_back(t1, -w);
                    if (cancelling && w * e.net < 0 && (t1 - t0) * (t1 - t0) * length2 > tol2)
                        (*cancelling)[s].push_back(o);
                }
                // Cancelled when the sum along e is zero except on pieces shorter than the tolerance
                // (or, on a segment shorter than twice the tolerance, than half of it: a scan's
                // edges may be far shorter than a voxel, and an edge nothing covers is a rim).
                std::sort(events.begin(), events.end());
                const double tolT = std::min(tolerance / std::sqrt(length2), 0.5);
                int sum = e.net;
                double from = 0.0;
                bool uncancelled = false;
                for (const auto& [t, change] : events) {
                    if (sum != 0 && t - from > tolT) uncancelled = true;
                    sum += change;
                    from = t;
                }
                if (sum != 0 && 1.0 - from > tolT) uncancelled = true;
                real[s] = uncancelled;
            }
        });
    return real;
}

}  // namespace volt
