#include "render/Geometry.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace volt {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}

Geometric::Geometric(const Affine& worldFromObject)
    : worldFromObject_(worldFromObject), objectFromWorld_(worldFromObject.inverse()) {}

bool Geometric::intersect(const Ray& ray, Hit& hit) const {
    const Vec3 o = objectFromWorld_.apply(ray.origin), d = objectFromWorld_.applyLinear(ray.dir);
    double t;
    Hit local;
    if (!hitLocal(o, d, ray.tMin, std::min(ray.tMax, hit.t), t, local)) return false;
    hit.t = t;
    hit.object = this;
    hit.part = local.part;
    hit.u = local.u;
    hit.v = local.v;
    return true;
}

void Geometric::intersectPacket(const Ray* rays, Hit* hits, const int* which, int count, bool* found) const {
    for (int from = 0; from < count; from += kPacket) {  // hitLocalPacket takes a packet at most
        const int n = std::min(kPacket, count - from);
        const int* in = which + from;
        Vec3 o[kPacket], d[kPacket];
        double t0[kPacket], t1[kPacket], t[kPacket];
        bool hit[kPacket];
        Hit local[kPacket];
        for (int w = 0; w < n; ++w) {
            const Ray& ray = rays[in[w]];
            o[w] = objectFromWorld_.apply(ray.origin), d[w] = objectFromWorld_.applyLinear(ray.dir);
            t0[w] = ray.tMin, t1[w] = std::min(ray.tMax, hits[in[w]].t);
        }
        hitLocalPacket(o, d, t0, t1, n, hit, t, local);
        for (int w = 0; w < n; ++w) {
            if (!hit[w]) continue;
            Hit& h = hits[in[w]];
            h.t = t[w];
            h.object = this;
            h.part = local[w].part;
            h.u = local[w].u;
            h.v = local[w].v;
            found[in[w]] = true;
        }
    }
}

void Geometric::surface(const Ray& ray, Hit& hit) const {
    hit.pointWS = ray.at(hit.t);
    const Vec3 n = objectFromWorld_.pullBackGradient(normalLocal(objectFromWorld_.apply(hit.pointWS), hit));
    const double len = n.length();
    hit.normalWS = len > 0.0 ? n / len : -ray.dir;
    hit.color = colorAt(hit);
}

openvdb::BBoxd Geometric::boundsWS() const {
    const openvdb::BBoxd local = boundsLocal();
    for (int a = 0; a < 3; ++a)
        if (!std::isfinite(local.min()[a]) || !std::isfinite(local.max()[a]))
            return {Vec3(-kInf), Vec3(kInf)};
    return worldFromObject_.applyToBox(local);
}

SphereObject::SphereObject(const Affine& worldFromObject, double radius)
    : Geometric(worldFromObject), radius_(radius) {
    if (!(radius > 0.0)) throw std::invalid_argument("a sphere's radius must be positive");
}

bool SphereObject::hitLocal(const Vec3& o, const Vec3& d, double t0, double t1, double& t, Hit&) const {
    // |o + t d|^2 = r^2, in the numerically stable form.
    const double a = d.dot(d), b = o.dot(d), c = o.dot(o) - radius_ * radius_;
    const double disc = b * b - a * c;
    if (disc < 0.0) return false;
    const double q = -(b + std::copysign(std::sqrt(disc), b));
    double ta = q / a, tb = q != 0.0 ? c / q : ta;
    if (ta > tb) std::swap(ta, tb);
    t = ta > t0 ? ta : tb;
    return t > t0 && t < t1;
}

PlaneObject::PlaneObject(const Affine& worldFromObject, const Vec3& point, const Vec3& normal)
    : Geometric(worldFromObject), point_(point), normal_(normal) {
    if (normal.length() == 0.0) throw std::invalid_argument("a plane's normal must not be zero");
    normal_.normalize();
}

bool PlaneObject::hitLocal(const Vec3& o, const Vec3& d, double t0, double t1, double& t, Hit&) const {
    const double dn = d.dot(normal_);
    if (dn == 0.0) return false;
    t = (point_ - o).dot(normal_) / dn;
    return t > t0 && t < t1;
}

openvdb::BBoxd PlaneObject::boundsLocal() const { return {Vec3(-kInf), Vec3(kInf)}; }

PolygonObject::PolygonObject(const Affine& worldFromObject, const std::vector<Vec3>& vertices)
    : Geometric(worldFromObject) {
    if (vertices.size() < 3) throw std::invalid_argument("a polygon needs at least 3 vertices");
    Vec3 n(0.0);
    for (std::size_t i = 0; i < vertices.size(); ++i)
        n += vertices[i].cross(vertices[(i + 1) % vertices.size()]);
    double extent = 0.0;
    for (const Vec3& p : vertices) bounds_.expand(p), extent = std::max(extent, (p - vertices[0]).length());
    if (!(n.length() > 1e-12 * extent * extent))
        throw std::invalid_argument("the polygon's vertices are collinear");
    normal_ = n.unit();
    origin_ = vertices[0];
    u_ = (std::abs(normal_[0]) < 0.9 ? Vec3(1, 0, 0) : Vec3(0, 1, 0)).cross(normal_).unit();
    v_ = normal_.cross(u_);
    for (const Vec3& p : vertices) {
        if (std::abs((p - origin_).dot(normal_)) > 1e-6 * extent)
            throw std::invalid_argument("the polygon is not planar");
        outline_.emplace_back((p - origin_).dot(u_), (p - origin_).dot(v_));
    }
}

bool PolygonObject::hitLocal(const Vec3& o, const Vec3& d, double t0, double t1, double& t, Hit&) const {
    const double dn = d.dot(normal_);
    if (dn == 0.0) return false;
    t = (origin_ - o).dot(normal_) / dn;
    if (!(t > t0 && t < t1)) return false;
    const Vec3 q = o + d * t - origin_;
    const double x = q.dot(u_), y = q.dot(v_);
    bool inside = false;  // crossing number
    for (std::size_t i = 0, j = outline_.size() - 1; i < outline_.size(); j = i++) {
        const openvdb::Vec2d &a = outline_[i], &b = outline_[j];
        if ((a[1] > y) != (b[1] > y) && x < a[0] + (y - a[1]) * (b[0] - a[0]) / (b[1] - a[1]))
            inside = !inside;
    }
    return inside;
}

BoxObject::BoxObject(const Affine& worldFromObject, const Vec3& size)
    : Geometric(worldFromObject), half_(size * 0.5) {
    if (!(size[0] > 0.0 && size[1] > 0.0 && size[2] > 0.0))
        throw std::invalid_argument("a box's sides must be positive");
}

bool BoxObject::hitLocal(const Vec3& o, const Vec3& d, double t0, double t1, double& t, Hit& hit) const {
    double enter = -kInf, exit = kInf;
    int enterAxis = 0, exitAxis = 0;
    for (int a = 0; a < 3; ++a) {
        if (d[a] == 0.0) {
            if (std::abs(o[a]) > half_[a]) return false;
            continue;
        }
        double ta = (-half_[a] - o[a]) / d[a], tb = (half_[a] - o[a]) / d[a];
        if (ta > tb) std::swap(ta, tb);
        if (ta > enter) enter = ta, enterAxis = a;
        if (tb < exit) exit = tb, exitAxis = a;
    }
    if (enter > exit) return false;
    if (enter > t0)
        t = enter, hit.part = enterAxis;
    else
        t = exit, hit.part = exitAxis;
    return t > t0 && t < t1;
}

Vec3 BoxObject::normalLocal(const Vec3& p, const Hit& hit) const {
    Vec3 n(0.0);
    n[hit.part] = p[hit.part] > 0.0 ? 1.0 : -1.0;
    return n;
}

}  // namespace volt
