#include "voxelize/Morphology.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace volt {

using openvdb::BBoxd;
using openvdb::Vec3d;

std::size_t Morphology::trees() const {
    return std::size_t(
        std::count_if(points.begin(), points.end(), [](const auto& p) { return p.parent < 0; }));
}

double Morphology::length() const {
    double sum = 0.0;
    for (const MorphologyPoint& p : points)
        if (p.parent >= 0) sum += (p.position - points[std::size_t(p.parent)].position).length();
    return sum;
}

BBoxd Morphology::bounds() const {
    BBoxd box;
    for (const MorphologyPoint& p : points)
        box.expand(BBoxd(p.position - Vec3d(p.radius), p.position + Vec3d(p.radius)));
    return box;
}

// In the plane of the axis: v along it from a, w away from it. The side of the hull touches the
// spheres where its outward normal (cos t, sin t), sin t = (ra - rb) / L, meets them; along the
// side (-sin t, cos t) those points lie at h = 0 and h = L cos t. Before the first the nearest
// feature is sphere a, past the second sphere b, between them the side's line.
double roundConeDistance(const Vec3d& p, const Vec3d& a, double ra, const Vec3d& b, double rb) {
    const Vec3d e = b - a;
    const double length = e.length();
    if (length <= std::abs(ra - rb))  // one sphere holds the other
        return ra >= rb ? (p - a).length() - ra : (p - b).length() - rb;
    const Vec3d u = e / length, q = p - a;
    const double v = q.dot(u), w = (q - u * v).length();
    const double s = (ra - rb) / length, c = std::sqrt(1.0 - s * s);
    const double h = v * c - w * s;
    if (h < 0.0) return q.length() - ra;
    if (h > length * c) return (p - b).length() - rb;
    return w * c + v * s - ra;
}

MorphologyShape::MorphologyShape(const Morphology& cell, double minRadius) {
    auto radius = [&](const MorphologyPoint& p) { return std::max(p.radius, minRadius); };
    for (const MorphologyPoint& p : cell.points) {
        thickened_ += p.radius < minRadius;
        const MorphologyPoint& from = p.parent >= 0 ? cell.points[std::size_t(p.parent)] : p;
        if (radius(p) > 0.0 || radius(from) > 0.0)
            segments_.push_back({from.position, p.position, radius(from), radius(p)});
    }
    if (segments_.empty()) throw std::invalid_argument("the morphology has no point of positive radius");
    if (segments_.size() > std::numeric_limits<std::uint32_t>::max() / 2)
        throw std::invalid_argument("the morphology has too many points");
    nodes_.reserve(2 * segments_.size() / 4 + 2);
    build(0, std::uint32_t(segments_.size()));
}

void MorphologyShape::build(std::uint32_t first, std::uint32_t count) {
    const std::size_t at = nodes_.size();
    nodes_.emplace_back();
    BBoxd box, centers;
    for (std::uint32_t i = first; i < first + count; ++i) {
        const Segment& s = segments_[i];
        box.expand(BBoxd(s.a - Vec3d(s.ra), s.a + Vec3d(s.ra)));
        box.expand(BBoxd(s.b - Vec3d(s.rb), s.b + Vec3d(s.rb)));
        centers.expand((s.a + s.b) * 0.5);
    }
    nodes_[at].box = box;
    if (count <= 4) {
        nodes_[at].first = first, nodes_[at].count = count;
        return;
    }
    const int axis = int(centers.maxExtent());
    const auto begin = segments_.begin() + first, middle = begin + count / 2;
    std::nth_element(begin, middle, begin + count, [axis](const Segment& x, const Segment& y) {
        return x.a[axis] + x.b[axis] < y.a[axis] + y.b[axis];
    });
    build(first, count / 2);
    nodes_[at].right = std::uint32_t(nodes_.size());
    build(first + count / 2, count - count / 2);
}

double MorphologyShape::areaBound() const {
    double sum = 0.0;
    for (const Segment& s : segments_)
        sum += M_PI * (s.ra + s.rb) * ((s.b - s.a).length() + std::abs(s.ra - s.rb)) +
               4.0 * M_PI * std::max(s.ra * s.ra, s.rb * s.rb);
    return sum;
}

double MorphologyShape::signedDistance(const Vec3d& p) const {
    auto boxDistance = [&p](const BBoxd& b) {
        Vec3d d;
        for (int a = 0; a < 3; ++a) d[a] = std::max({b.min()[a] - p[a], 0.0, p[a] - b.max()[a]});
        return d.length();
    };
    double best = std::numeric_limits<double>::infinity();
    std::uint32_t stack[64];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
        const Node& n = nodes_[stack[--top]];
        if (boxDistance(n.box) >= best) continue;
        if (n.count > 0) {
            for (std::uint32_t i = n.first; i < n.first + n.count; ++i) {
                const Segment& s = segments_[i];
                best = std::min(best, roundConeDistance(p, s.a, s.ra, s.b, s.rb));
            }
            continue;
        }
        const std::uint32_t left = std::uint32_t(&n - nodes_.data()) + 1;
        const bool leftFirst = boxDistance(nodes_[left].box) <= boxDistance(nodes_[n.right].box);
        stack[top++] = leftFirst ? n.right : left;  // the nearer child is searched first
        stack[top++] = leftFirst ? left : n.right;
    }
    return best;
}

}  // namespace volt
