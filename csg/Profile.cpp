#include "csg/Profile.h"

#include "csg/Distances.h"
#include "util/InputChecks.h"
#include "voxelize/Primitives.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace volt::csg {
namespace {

using openvdb::BBoxd;
using openvdb::Vec2d;
using openvdb::Vec3d;

class Circle final : public Profile {
public:
    explicit Circle(double r) : r_(r) { requirePositive(r, "radius"); }
    double distance(const Vec2d& p) const override { return p.length() - r_; }
    BBoxd bounds() const override { return {Vec3d(-r_, -r_, 0), Vec3d(r_, r_, 0)}; }

private:
    double r_;
};

class Rectangle final : public Profile {
public:
    Rectangle(double w, double h) : half_(0.5 * w, 0.5 * h) {
        requirePositive(w, "width");
        requirePositive(h, "height");
    }
    double distance(const Vec2d& p) const override {
        const double dx = std::abs(p[0]) - half_[0], dy = std::abs(p[1]) - half_[1];
        return extrusionDistance(dx, dy);
    }
    BBoxd bounds() const override { return {Vec3d(-half_[0], -half_[1], 0), Vec3d(half_[0], half_[1], 0)}; }

private:
    Vec2d half_;
};

class PolygonProfile final : public Profile {
public:
    explicit PolygonProfile(std::vector<Vec2d> vertices) : outline_(std::move(vertices)) {
        requireSimpleOutline(outline_);
        for (const Vec2d& v : outline_) bounds_.expand(Vec3d(v[0], v[1], 0));
    }
    double distance(const Vec2d& p) const override { return polygonDistance(outline_, p); }
    BBoxd bounds() const override { return bounds_; }

private:
    std::vector<Vec2d> outline_;
    BBoxd bounds_;
};

class Combined final : public Profile {
public:
    Combined(Solid::Kind kind, std::vector<ProfilePtr> operands)
        : kind_(kind), operands_(std::move(operands)), evaluations_(compositeEvaluations(operands_, "the profile")) {}
    double distance(const Vec2d& p) const override {
        double d = operands_[0]->distance(p);
        for (std::size_t i = 1; i < operands_.size(); ++i) d = combine(kind_, d, operands_[i]->distance(p));
        return d;
    }
    double evaluations() const override { return evaluations_; }
    BBoxd bounds() const override {
        std::vector<BBoxd> boxes;
        for (const auto& o : operands_) boxes.push_back(o->bounds());
        return combinedBounds(kind_, boxes);
    }

private:
    Solid::Kind kind_;
    std::vector<ProfilePtr> operands_;
    double evaluations_;
};

class Transformed final : public Profile {
public:
    Transformed(ProfilePtr p, const Affine& toParent, double minScale)
        : p_(std::move(p)), toParent_(toParent), toLocal_(toParent.inverse()), scale_(minScale) {}
    double distance(const Vec2d& q) const override {
        const Vec3d l = toLocal_.apply(Vec3d(q[0], q[1], 0));
        return scale_ * p_->distance(Vec2d(l[0], l[1]));
    }
    BBoxd bounds() const override { return toParent_.applyToBox(p_->bounds()); }
    double evaluations() const override { return 1.0 + p_->evaluations(); }

private:
    ProfilePtr p_;
    Affine toParent_, toLocal_;
    double scale_;
};

class Offset final : public Profile {
public:
    Offset(ProfilePtr p, double r) : p_(std::move(p)), r_(r) {}
    double distance(const Vec2d& q) const override { return p_->distance(q) - r_; }
    double evaluations() const override { return 1.0 + p_->evaluations(); }
    BBoxd bounds() const override {
        const BBoxd b = p_->bounds();
        if (r_ <= 0.0) return b;
        return {b.min() - Vec3d(r_, r_, 0), b.max() + Vec3d(r_, r_, 0)};
    }

private:
    ProfilePtr p_;
    double r_;
};

// The farthest the profile reaches from the origin.
double reach(const BBoxd& b) {
    double r = 0.0;
    for (double x : {b.min()[0], b.max()[0]})
        for (double y : {b.min()[1], b.max()[1]}) r = std::max(r, std::hypot(x, y));
    return r;
}

class Extrusion final : public Shape {
public:
    double evaluations() const override { return 1.0 + p_->evaluations(); }
    Extrusion(ProfilePtr p, double h, double twistDegrees, double scale)
        : p_(std::move(p)), h_(h), twist_(twistDegrees * M_PI / 180.0), scale_(scale) {
        requirePositive(h, "height");
        requirePositive(scale, "scale");
        requireFinite(twistDegrees, "twist");
        // d = s(z) * d2(R(-theta(z)) xy / s(z)): along z it moves by the profile's reach times the
        // twist rate and the taper rate (a bound; 1 when straight).
        const double r = reach(p_->bounds()) * std::max(1.0, scale_);
        lipschitz_ = std::hypot(1.0, r * twist_ / h_) + r * std::abs(scale_ - 1.0) / h_;
    }
    double signedDistance(const Vec3d& p) const override {
        const double t = std::clamp(p[2] / h_, 0.0, 1.0);
        const double s = 1.0 + (scale_ - 1.0) * t, a = -twist_ * t;
        const double c = std::cos(a), sn = std::sin(a);
        const Vec2d q((c * p[0] - sn * p[1]) / s, (sn * p[0] + c * p[1]) / s);
        return extrusionDistance(s * p_->distance(q), std::abs(p[2] - 0.5 * h_) - 0.5 * h_);
    }
    BBoxd boundsWS() const override {
        const BBoxd b = p_->bounds();
        if (twist_ == 0.0 && scale_ <= 1.0)
            return {Vec3d(b.min()[0], b.min()[1], 0), Vec3d(b.max()[0], b.max()[1], h_)};
        const double r = reach(b) * std::max(1.0, scale_);
        return {Vec3d(-r, -r, 0), Vec3d(r, r, h_)};
    }
    double lipschitz() const override { return lipschitz_; }

private:
    ProfilePtr p_;
    double h_, twist_, scale_, lipschitz_ = 1.0;
};

class Revolution final : public Shape {
public:
    double evaluations() const override { return 1.0 + p_->evaluations(); }
    Revolution(ProfilePtr p, double degrees) : p_(std::move(p)), angle_(degrees * M_PI / 180.0) {
        requirePositive(degrees, "degrees");
        const BBoxd b = p_->bounds();
        if (b.min()[0] < -1e-9 * std::max(1.0, b.max()[0]))
            throw std::invalid_argument(
                "the profile must lie at x >= 0, on one side of the axis (it reaches x = " +
                std::to_string(b.min()[0]) + ")");
        full_ = degrees >= 360.0;
        end_ = Vec2d(std::cos(angle_), -std::sin(angle_));  // the last meridian's direction in xz
    }
    double signedDistance(const Vec3d& p) const override {
        const double d = p_->distance(Vec2d(std::hypot(p[0], p[2]), p[1]));
        if (full_) return d;
        double phi = std::atan2(-p[2], p[0]);  // the sweep's angle, 0 at +x, toward -z
        if (phi < 0.0) phi += 2.0 * M_PI;
        const double first = sheet(p, Vec2d(1, 0)), last = sheet(p, end_);
        if (phi > angle_) return std::min(first, last);
        return d < 0.0 ? std::max(d, -std::min(plane(p, Vec2d(1, 0)), plane(p, end_))) : d;
    }
    BBoxd boundsWS() const override {
        const BBoxd b = p_->bounds();
        const double r = std::max(std::abs(b.min()[0]), std::abs(b.max()[0]));
        return {Vec3d(-r, b.min()[1], -r), Vec3d(r, b.max()[1], r)};
    }

private:
    // Distance to the profile standing in the half-plane of direction `e` (in xz): exact, as to a
    // flat region.
    double sheet(const Vec3d& p, const Vec2d& e) const {
        const double u = p[0] * e[0] + p[2] * e[1], w = -p[0] * e[1] + p[2] * e[0];
        const double in = std::max(p_->distance(Vec2d(u, p[1])), 0.0);
        return std::sqrt(in * in + w * w);
    }
    // Distance to the half-plane itself (bounded by the axis).
    static double plane(const Vec3d& p, const Vec2d& e) {
        const double u = p[0] * e[0] + p[2] * e[1], w = -p[0] * e[1] + p[2] * e[0];
        return u >= 0.0 ? std::abs(w) : std::hypot(u, w);
    }

    ProfilePtr p_;
    double angle_;
    bool full_ = true;
    Vec2d end_;
};

}  // namespace

ProfilePtr circleProfile(double radius) { return std::make_shared<Circle>(radius); }
ProfilePtr rectangleProfile(double width, double height) {
    return std::make_shared<Rectangle>(width, height);
}
ProfilePtr polygonProfile(const std::vector<Vec2d>& vertices) {
    return std::make_shared<PolygonProfile>(vertices);
}
ProfilePtr combinedProfile(Solid::Kind kind, std::vector<ProfilePtr> operands) {
    return std::make_shared<Combined>(kind, std::move(operands));
}
ProfilePtr transformedProfile(ProfilePtr profile, const Affine& toParent, double minScale) {
    return std::make_shared<Transformed>(std::move(profile), toParent, minScale);
}
ProfilePtr offsetProfile(ProfilePtr profile, double r) {
    requireFinite(r, "the offset");
    return std::make_shared<Offset>(std::move(profile), r);
}
ShapePtr extrudeShape(ProfilePtr profile, double height, double twistDegrees, double scale) {
    return std::make_shared<Extrusion>(std::move(profile), height, twistDegrees, scale);
}
ShapePtr revolveShape(ProfilePtr profile, double degrees) {
    return std::make_shared<Revolution>(std::move(profile), degrees);
}

}  // namespace volt::csg
