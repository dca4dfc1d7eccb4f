#include "csg/Distances.h"

#include "util/InputChecks.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace volt::csg {
namespace {

using openvdb::BBoxd;
using openvdb::Vec3d;

BBoxd grown(BBoxd box, double r) {
    if (r > 0.0) box.expand(r);
    return box;
}

class Combined final : public Shape {
public:
    Combined(Solid::Kind kind, std::vector<ShapePtr> operands)
        : kind_(kind), operands_(std::move(operands)), evaluations_(compositeEvaluations(operands_, "the operation")) {}
    double signedDistance(const Vec3d& p) const override {
        double d = operands_[0]->signedDistance(p);
        for (std::size_t i = 1; i < operands_.size(); ++i)
            d = combine(kind_, d, operands_[i]->signedDistance(p));
        return d;
    }
    double evaluations() const override { return evaluations_; }
    BBoxd boundsWS() const override {
        std::vector<BBoxd> boxes;
        for (const auto& o : operands_) boxes.push_back(o->boundsWS());
        return combinedBounds(kind_, boxes);
    }
    double lipschitz() const override {
        double l = 1.0;
        for (const ShapePtr& o : operands_) l = std::max(l, o->lipschitz());
        return l;
    }

private:
    Solid::Kind kind_;
    std::vector<ShapePtr> operands_;
    double evaluations_;
};

class Transformed final : public Shape {
public:
    Transformed(ShapePtr shape, const Affine& toWorld, double minScale)
        : shape_(std::move(shape)), toWorld_(toWorld), toLocal_(toWorld.inverse()), scale_(minScale) {}
    double signedDistance(const Vec3d& p) const override {
        return scale_ * shape_->signedDistance(toLocal_.apply(p));
    }
    BBoxd boundsWS() const override {
        const BBoxd local = shape_->boundsWS();
        for (int a = 0; a < 3; ++a)
            if (!std::isfinite(local.min()[a]) || !std::isfinite(local.max()[a]))
                return {Vec3d(-std::numeric_limits<double>::infinity()),
                        Vec3d(std::numeric_limits<double>::infinity())};
        return toWorld_.applyToBox(local);
    }
    double lipschitz() const override { return shape_->lipschitz(); }
    double evaluations() const override { return 1.0 + shape_->evaluations(); }

private:
    ShapePtr shape_;
    Affine toWorld_, toLocal_;
    double scale_;
};

class Offset final : public Shape {
public:
    Offset(ShapePtr shape, double r) : shape_(std::move(shape)), r_(r) {}
    double signedDistance(const Vec3d& p) const override { return shape_->signedDistance(p) - r_; }
    BBoxd boundsWS() const override { return grown(shape_->boundsWS(), r_); }
    double lipschitz() const override { return shape_->lipschitz(); }
    double evaluations() const override { return 1.0 + shape_->evaluations(); }

private:
    ShapePtr shape_;
    double r_;
};

// The wall within `thickness` inside the surface: the shape less the shape shrunk by it.
class Shell final : public Shape {
public:
    Shell(ShapePtr shape, double thickness) : shape_(std::move(shape)), thickness_(thickness) {}
    double signedDistance(const Vec3d& p) const override {
        const double d = shape_->signedDistance(p);
        return std::max(d, -d - thickness_);
    }
    BBoxd boundsWS() const override { return shape_->boundsWS(); }
    double lipschitz() const override { return shape_->lipschitz(); }
    double evaluations() const override { return 1.0 + shape_->evaluations(); }

private:
    ShapePtr shape_;
    double thickness_;
};

class Blend final : public Shape {
public:
    Blend(Solid::Kind kind, ShapePtr a, ShapePtr b, double r)
        : kind_(kind), a_(std::move(a)), b_(std::move(b)), r_(r),
          evaluations_(compositeEvaluations(std::vector<ShapePtr>{a_, b_}, "the blend")) {}
    double evaluations() const override { return evaluations_; }
    double signedDistance(const Vec3d& p) const override {
        return blend(kind_, a_->signedDistance(p), b_->signedDistance(p), r_);
    }
    BBoxd boundsWS() const override {
        BBoxd box = a_->boundsWS();
        if (kind_ == Solid::Kind::Union) {
            box.expand(b_->boundsWS());
            return grown(box, r_);  // the fillet lies within r of both surfaces
        }
        return combinedBounds(kind_, {box, b_->boundsWS()});
    }
    double lipschitz() const override { return std::sqrt(2.0) * std::max(a_->lipschitz(), b_->lipschitz()); }

private:
    Solid::Kind kind_;
    ShapePtr a_, b_;
    double r_;
    double evaluations_;
};

}  // namespace

BBoxd combinedBounds(Solid::Kind kind, const std::vector<BBoxd>& boxes) {
    BBoxd b = boxes[0];
    for (std::size_t i = 1; i < boxes.size() && kind != Solid::Kind::Difference; ++i) {
        if (kind == Solid::Kind::Union) {
            b.expand(boxes[i]);
        } else {
            b.min() = openvdb::math::maxComponent(b.min(), boxes[i].min());
            b.max() = openvdb::math::minComponent(b.max(), boxes[i].max());
        }
    }
    return b;
}

double blend(Solid::Kind kind, double a, double b, double r) {
    switch (kind) {
    case Solid::Kind::Union: {
        const double u = std::max(r - a, 0.0), v = std::max(r - b, 0.0);
        return std::max(r, std::min(a, b)) - std::sqrt(u * u + v * v);
    }
    case Solid::Kind::Intersection: {
        const double u = std::max(r + a, 0.0), v = std::max(r + b, 0.0);
        return std::min(-r, std::max(a, b)) + std::sqrt(u * u + v * v);
    }
    default: return blend(Solid::Kind::Intersection, a, -b, r);
    }
}

ShapePtr distanceOf(const Solid& s, const char* operation) {
    switch (s.kind) {
    case Solid::Kind::Shape: return s.shape;
    case Solid::Kind::Transform:
        return std::make_shared<Transformed>(distanceOf(*s.children[0], operation), s.toParent, s.minScale);
    case Solid::Kind::Union:
    case Solid::Kind::Intersection:
    case Solid::Kind::Difference: {
        std::vector<ShapePtr> operands;
        for (const SolidPtr& c : s.children) operands.push_back(distanceOf(*c, operation));
        return std::make_shared<Combined>(s.kind, std::move(operands));
    }
    case Solid::Kind::Mesh:
    case Solid::Kind::Volume:
        throw std::invalid_argument(std::string(operation) + " works on distances, which " + s.path +
                                    " does not have here: use primitives, profiles and their operations");
    case Solid::Kind::Color: break;
    }
    throw std::invalid_argument(std::string(operation) + " of a color(): color the result instead");
}

ShapePtr offsetShape(ShapePtr shape, double r) {
    requireFinite(r, "the offset");
    return std::make_shared<Offset>(std::move(shape), r);
}

ShapePtr shellShape(ShapePtr shape, double thickness) {
    requirePositive(thickness, "the thickness");
    return std::make_shared<Shell>(std::move(shape), thickness);
}

ShapePtr blendShape(Solid::Kind kind, ShapePtr a, ShapePtr b, double radius) {
    requirePositive(radius, "the radius");
    return std::make_shared<Blend>(kind, std::move(a), std::move(b), radius);
}

}  // namespace volt::csg
