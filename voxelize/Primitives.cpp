#include "voxelize/Primitives.h"

#include "util/InputChecks.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace volt {
namespace {

using openvdb::Vec2d;

// Distance from p to the segment [a, b] in the plane.
double segmentDistance(const Vec2d& p, const Vec2d& a, const Vec2d& b) {
    const Vec2d ab = b - a, ap = p - a;
    const double len2 = ab.dot(ab);
    const double t = len2 > 0.0 ? std::clamp(ap.dot(ab) / len2, 0.0, 1.0) : 0.0;
    return (ap - ab * t).length();
}

}  // namespace

void requireSimpleOutline(const std::vector<Vec2d>& outline) {
    const std::size_t n = outline.size();
    if (n < 3) throw std::invalid_argument("a polygon needs at least 3 vertices");
    // Relative to the first vertex and scaled by the outline's size, so that 1e308 squares to 1.
    double size = 0.0;
    for (const Vec2d& v : outline) size = std::max({size, std::abs(v[0] - outline[0][0]), std::abs(v[1] - outline[0][1])});
    if (!(size > 0.0) || !std::isfinite(size)) throw std::invalid_argument("the polygon's vertices are collinear");
    std::vector<Vec2d> p(n);
    for (std::size_t i = 0; i < n; ++i) p[i] = (outline[i] - outline[0]) / size;
    // Collinear: every vertex on the line from the first to the farthest (at distance ~1 now).
    std::size_t far = 0;
    for (std::size_t i = 1; i < n; ++i) far = p[i].lengthSqr() > p[far].lengthSqr() ? i : far;
    double spread = 0.0;
    for (const Vec2d& v : p) spread = std::max(spread, std::abs(p[far][0] * v[1] - p[far][1] * v[0]));
    if (!(spread > 1e-12)) throw std::invalid_argument("the polygon's vertices are collinear");
    // Edges i and j (not neighbours) must not meet; an outline of many vertices is checked
    // against its bounding boxes first.
    auto orient = [](const Vec2d& a, const Vec2d& b, const Vec2d& c) {
        const double v = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
        return v > 1e-15 ? 1 : v < -1e-15 ? -1 : 0;
    };
    auto within = [](const Vec2d& a, const Vec2d& b, const Vec2d& c) {  // c on segment ab, collinear
        return std::min(a[0], b[0]) - 1e-15 <= c[0] && c[0] <= std::max(a[0], b[0]) + 1e-15 &&
               std::min(a[1], b[1]) - 1e-15 <= c[1] && c[1] <= std::max(a[1], b[1]) + 1e-15;
    };
    for (std::size_t i = 0; i < n && n <= 20000; ++i)
        for (std::size_t j = i + 2; j < n; ++j) {
            if (i == 0 && j == n - 1) continue;  // neighbours across the closing corner
            const Vec2d &a = p[i], &b = p[(i + 1) % n], &c = p[j], &d = p[(j + 1) % n];
            if (std::max(a[0], b[0]) < std::min(c[0], d[0]) || std::max(c[0], d[0]) < std::min(a[0], b[0]) ||
                std::max(a[1], b[1]) < std::min(c[1], d[1]) || std::max(c[1], d[1]) < std::min(a[1], b[1]))
                continue;
            const int o1 = orient(a, b, c), o2 = orient(a, b, d), o3 = orient(c, d, a), o4 = orient(c, d, b);
            const bool meet = (o1 != o2 && o3 != o4) || (o1 == 0 && within(a, b, c)) || (o2 == 0 && within(a, b, d)) ||
                              (o3 == 0 && within(c, d, a)) || (o4 == 0 && within(c, d, b));
            if (meet)
                throw std::invalid_argument("the polygon's edges " + std::to_string(i + 1) + " and " +
                                            std::to_string(j + 1) +
                                            " cross: give its vertices in order around it (a simple polygon)");
        }
}

double polygonDistance(const std::vector<Vec2d>& outline, const Vec2d& q) {
    double d = std::numeric_limits<double>::infinity();
    bool inside = false;
    for (std::size_t i = 0, j = outline.size() - 1; i < outline.size(); j = i++) {
        const Vec2d &a = outline[i], &b = outline[j];
        d = std::min(d, segmentDistance(q, a, b));
        if ((a[1] > q[1]) != (b[1] > q[1]) && q[0] < a[0] + (b[0] - a[0]) * (q[1] - a[1]) / (b[1] - a[1]))
            inside = !inside;
    }
    return inside ? -d : d;
}

double extrusionDistance(double d2, double dAxis) {
    const double a = std::max(d2, 0.0), b = std::max(dAxis, 0.0);
    return std::min(std::max(d2, dAxis), 0.0) + std::sqrt(a * a + b * b);
}

// --- Sphere ---------------------------------------------------------------------------------
Sphere::Sphere(double radius) : radius_(radius) { requirePositive(radius, "radius"); }
BBoxd Sphere::boundsWS() const { return {Vec3d(-radius_), Vec3d(radius_)}; }

// --- Ellipsoid: the closest point x_i = e_i^2 y_i / (t + e_i^2) on the surface solves
// F(t) = sum (e_i y_i / (t + e_i^2))^2 - 1 = 0, with F decreasing on t > -min e_i^2.
Ellipsoid::Ellipsoid(const Vec3d& radii) : radii_(radii) {
    for (int i = 0; i < 3; ++i) requirePositive(radii[i], "each radius");
}

double Ellipsoid::signedDistance(const Vec3d& p) const {
    const double emin = std::min({radii_[0], radii_[1], radii_[2]});
    const double emax = std::max({radii_[0], radii_[1], radii_[2]});
    Vec3d y(std::abs(p[0]), std::abs(p[1]), std::abs(p[2]));
    // On a symmetry plane of the smallest axis the root escapes to the pole; nudge off it.
    for (int i = 0; i < 3; ++i)
        if (radii_[i] == emin) y[i] = std::max(y[i], 1e-12 * emin);
    // Bisect on tau = t + min e_i^2 > 0, computing each t + e_i^2 from tau without cancellation:
    // inside, the root may lie within a hair of tau = 0, so there the midpoint is geometric.
    const double shift = emin * emin;
    auto denominator = [&](int i, double tau) {
        return radii_[i] == emin ? tau : tau + (radii_[i] * radii_[i] - shift);
    };
    auto F = [&](double tau) {
        double s = 0.0;
        for (int i = 0; i < 3; ++i) {
            const double q = radii_[i] * y[i] / denominator(i, tau);
            s += q * q;
        }
        return s - 1.0;
    };
    const bool inside = F(shift) < 0.0;
    double lo = inside ? 1e-30 * shift : shift, hi = inside ? shift : shift + emax * y.length() + emax * emax;
    for (int it = 0; it < 400 && hi - lo > 1e-15 * hi; ++it) {
        const double mid = inside && hi > 1e3 * lo ? std::sqrt(lo * hi) : 0.5 * (lo + hi);
        (F(mid) > 0.0 ? lo : hi) = mid;
    }
    const double tau = 0.5 * (lo + hi);
    Vec3d x;
    for (int i = 0; i < 3; ++i) x[i] = radii_[i] * radii_[i] * y[i] / denominator(i, tau);
    const double d = (x - y).length();
    return inside ? -d : d;
}

// --- Box ------------------------------------------------------------------------------------
Box::Box(const Vec3d& size) : half_(size * 0.5) {
    for (int i = 0; i < 3; ++i) requirePositive(size[i], "each side");
}

double Box::signedDistance(const Vec3d& p) const {
    const Vec3d q(std::abs(p[0]) - half_[0], std::abs(p[1]) - half_[1], std::abs(p[2]) - half_[2]);
    const Vec3d outside(std::max(q[0], 0.0), std::max(q[1], 0.0), std::max(q[2], 0.0));
    return outside.length() + std::min(std::max({q[0], q[1], q[2]}), 0.0);
}

// --- Cylinder -------------------------------------------------------------------------------
Cylinder::Cylinder(double radius, double height) : radius_(radius), halfHeight_(0.5 * height) {
    requirePositive(radius, "radius");
    requirePositive(height, "height");
}

double Cylinder::signedDistance(const Vec3d& p) const {
    return extrusionDistance(std::hypot(p[0], p[2]) - radius_, std::abs(p[1]) - halfHeight_);
}

BBoxd Cylinder::boundsWS() const {
    return {Vec3d(-radius_, -halfHeight_, -radius_), Vec3d(radius_, halfHeight_, radius_)};
}

// --- Cone: a frustum from radius r0 at y = -h/2 to r1 at y = +h/2, by its meridian section ---
Cone::Cone(double bottomRadius, double height, double topRadius)
    : r0_(bottomRadius), r1_(topRadius), halfHeight_(0.5 * height) {
    requirePositive(height, "height");
    if (!(bottomRadius >= 0.0 && topRadius >= 0.0) || !(bottomRadius + topRadius > 0.0))
        throw std::invalid_argument("radii must be non-negative and not both zero");
}

double Cone::signedDistance(const Vec3d& p) const {
    const Vec2d q(std::hypot(p[0], p[2]), p[1]);
    const Vec2d b0(0.0, -halfHeight_), b1(r0_, -halfHeight_), t1(r1_, halfHeight_), t0(0.0, halfHeight_);
    const double d =
        std::min({segmentDistance(q, b0, b1), segmentDistance(q, b1, t1), segmentDistance(q, t1, t0)});
    const double radiusAtY = r0_ + (r1_ - r0_) * (q[1] + halfHeight_) / (2.0 * halfHeight_);
    const bool inside = std::abs(q[1]) <= halfHeight_ && q[0] <= radiusAtY;
    return inside ? -d : d;
}

BBoxd Cone::boundsWS() const {
    const double r = std::max(r0_, r1_);
    return {Vec3d(-r, -halfHeight_, -r), Vec3d(r, halfHeight_, r)};
}

// --- Torus ----------------------------------------------------------------------------------
Torus::Torus(double majorRadius, double minorRadius) : major_(majorRadius), minor_(minorRadius) {
    requirePositive(majorRadius, "major radius");
    requirePositive(minorRadius, "minor radius");
}

double Torus::signedDistance(const Vec3d& p) const {
    return std::hypot(std::hypot(p[0], p[2]) - major_, p[1]) - minor_;
}

BBoxd Torus::boundsWS() const {
    const double r = major_ + minor_;
    return {Vec3d(-r, -minor_, -r), Vec3d(r, minor_, r)};
}

// --- Hexagonal prism: fold the point onto the flat whose normal is nearest in angle ---------
HexPrism::HexPrism(double radius, double height) : radius_(radius), halfHeight_(0.5 * height) {
    requirePositive(radius, "radius");
    requirePositive(height, "height");
}

double HexPrism::signedDistance(const Vec3d& p) const {
    constexpr double kSector = M_PI / 3.0;
    const double theta = std::atan2(p[2], p[0]);
    const double phi =
        kSector * (std::round((theta - 0.5 * kSector) / kSector) + 0.5);  // flat normals at 30 + 60k deg
    const double c = std::cos(phi), s = std::sin(phi);
    const double along = c * p[0] + s * p[2], across = -s * p[0] + c * p[2];
    const double apothem = radius_ * std::sqrt(3.0) * 0.5, halfEdge = 0.5 * radius_;
    const double dx = along - apothem, dz = std::max(std::abs(across) - halfEdge, 0.0);
    const double d2 = dx > 0.0 ? std::hypot(dx, dz) : dx;
    return extrusionDistance(d2, std::abs(p[1]) - halfHeight_);
}

BBoxd HexPrism::boundsWS() const {
    const double z = radius_ * std::sqrt(3.0) * 0.5;
    return {Vec3d(-radius_, -halfHeight_, -z), Vec3d(radius_, halfHeight_, z)};
}

// --- Polygon --------------------------------------------------------------------------------
Polygon::Polygon(const std::vector<Vec3d>& vertices, double thickness) : halfThickness_(0.5 * thickness) {
    requirePositive(thickness, "thickness");
    if (vertices.size() < 3) throw std::invalid_argument("a polygon needs at least 3 vertices");
    // Newell's normal, robust for any simple polygon, of the vertices relative to the first and
    // scaled by their spread (so that coordinates of 1e308 do not overflow).
    double size = 0.0;
    for (const Vec3d& v : vertices)
        for (int a = 0; a < 3; ++a) size = std::max(size, std::abs(v[a] - vertices[0][a]));
    if (!(size > 0.0) || !std::isfinite(size)) throw std::invalid_argument("the polygon's vertices are collinear");
    Vec3d n(0.0);
    for (std::size_t i = 0; i < vertices.size(); ++i) {
        const Vec3d a = (vertices[i] - vertices[0]) / size, b = (vertices[(i + 1) % vertices.size()] - vertices[0]) / size;
        n += Vec3d((a[1] - b[1]) * (a[2] + b[2]), (a[2] - b[2]) * (a[0] + b[0]), (a[0] - b[0]) * (a[1] + b[1]));
    }
    if (!(n.length() > 1e-12)) throw std::invalid_argument("the polygon's vertices are collinear, or its edges cross");
    normal_ = n.unit();
    origin_ = vertices[0];
    for (const Vec3d& v : vertices)
        if (std::abs(normal_.dot(v - origin_)) > 1e-6 * size)
            throw std::invalid_argument("the polygon's vertices do not lie in one plane");
    u_ = (std::abs(normal_[0]) < 0.9 ? Vec3d(1, 0, 0) : Vec3d(0, 1, 0)).cross(normal_).unit();
    v_ = normal_.cross(u_);
    for (const Vec3d& v : vertices) {
        outline_.emplace_back(u_.dot(v - origin_), v_.dot(v - origin_));
        bounds_.expand(v + normal_ * halfThickness_);
        bounds_.expand(v - normal_ * halfThickness_);
    }
    requireSimpleOutline(outline_);
}

double Polygon::signedDistance(const Vec3d& p) const {
    const Vec3d r = p - origin_;
    return extrusionDistance(polygonDistance(outline_, Vec2d(u_.dot(r), v_.dot(r))),
                             std::abs(normal_.dot(r)) - halfThickness_);
}

// --- HalfSpace ------------------------------------------------------------------------------
HalfSpace::HalfSpace(const Vec3d& normal, double offset) : offset_(offset) {
    if (!(normal.length() > 0.0)) throw std::invalid_argument("normal must not be zero");
    const double len = normal.length();
    normal_ = normal / len;
    offset_ = offset / len;
}

BBoxd HalfSpace::boundsWS() const {
    const double inf = std::numeric_limits<double>::infinity();
    return {Vec3d(-inf), Vec3d(inf)};
}

}  // namespace volt
