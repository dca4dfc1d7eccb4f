#pragma once
// Class 1 of the paper: geometric objects. Each is intersected in its own frame - the ray is
// carried there without renormalizing its direction, so t is the same world distance - and
// takes any affine transform (a scaled sphere is an ellipsoid).
//
//   auto ball = std::make_unique<volt::SphereObject>(worldFromObject, 10.0);
//   auto floor = std::make_unique<volt::PolygonObject>(Affine{}, corners);

#include "volume/Affine.h"
#include "render/Object.h"

#include <vector>

namespace volt {

class Geometric : public Object {
public:
    explicit Geometric(const Affine& worldFromObject);

    bool intersect(const Ray& ray, Hit& hit) const final;
    /// intersect() for each ray, through hitLocalPacket().
    void intersectPacket(const Ray* rays, Hit* hits, const int* which, int count, bool* found) const final;
    void surface(const Ray& ray, Hit& hit) const final;
    openvdb::BBoxd boundsWS() const final;

protected:
    /// The nearest t in (t0, t1) along o + t d (object frame, d not unit); may set hit.part/u/v.
    virtual bool hitLocal(const Vec3& o, const Vec3& d, double t0, double t1, double& t, Hit& hit) const = 0;
    /// hitLocal() for count <= kPacket rays: found[w], t[w] and hits[w] as hitLocal() gives them
    /// for ray w. Ray by ray, unless the kind has a packet test (a mesh: Embree's).
    virtual void hitLocalPacket(const Vec3* o, const Vec3* d, const double* t0, const double* t1, int count,
                                bool* found, double* t, Hit* hits) const {
        for (int w = 0; w < count; ++w) found[w] = hitLocal(o[w], d[w], t0[w], t1[w], t[w], hits[w]);
    }
    /// The outward normal at a hit point, object frame, any length.
    virtual Vec3 normalLocal(const Vec3& p, const Hit& hit) const = 0;
    virtual Vec3 colorAt(const Hit&) const { return material.color; }
    /// Empty or infinite where unbounded.
    virtual openvdb::BBoxd boundsLocal() const = 0;

private:
    Affine worldFromObject_, objectFromWorld_;
};

class SphereObject final : public Geometric {
public:
    SphereObject(const Affine& worldFromObject, double radius);

private:
    bool hitLocal(const Vec3& o, const Vec3& d, double t0, double t1, double& t, Hit& hit) const override;
    Vec3 normalLocal(const Vec3& p, const Hit&) const override { return p; }
    openvdb::BBoxd boundsLocal() const override { return {Vec3(-radius_), Vec3(radius_)}; }
    double radius_;
};

/// The plane through `point` with normal `normal`; unbounded.
class PlaneObject final : public Geometric {
public:
    PlaneObject(const Affine& worldFromObject, const Vec3& point, const Vec3& normal);

private:
    bool hitLocal(const Vec3& o, const Vec3& d, double t0, double t1, double& t, Hit& hit) const override;
    Vec3 normalLocal(const Vec3&, const Hit&) const override { return normal_; }
    openvdb::BBoxd boundsLocal() const override;
    Vec3 point_, normal_;
};

/// A planar polygon (convex or not, no holes), its normal by Newell's method from the vertex
/// order (counterclockwise seen from the front). Throws std::invalid_argument if degenerate.
class PolygonObject final : public Geometric {
public:
    PolygonObject(const Affine& worldFromObject, const std::vector<Vec3>& vertices);

private:
    bool hitLocal(const Vec3& o, const Vec3& d, double t0, double t1, double& t, Hit& hit) const override;
    Vec3 normalLocal(const Vec3&, const Hit&) const override { return normal_; }
    openvdb::BBoxd boundsLocal() const override { return bounds_; }
    std::vector<openvdb::Vec2d> outline_;  ///< in the plane's (u, v) frame
    Vec3 origin_, u_, v_, normal_;
    openvdb::BBoxd bounds_;
};

/// An axis-aligned box of full side lengths `size`, centered at the origin.
class BoxObject final : public Geometric {
public:
    BoxObject(const Affine& worldFromObject, const Vec3& size);

private:
    bool hitLocal(const Vec3& o, const Vec3& d, double t0, double t1, double& t, Hit& hit) const override;
    Vec3 normalLocal(const Vec3& p, const Hit& hit) const override;
    openvdb::BBoxd boundsLocal() const override { return {-half_, half_}; }
    Vec3 half_;
};

}  // namespace volt
