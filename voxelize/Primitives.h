#pragma once
// The geometric primitives of the CSG language, each centered at the origin with its axis along
// +y, each with an exact signed distance (negative inside):
//
//   Sphere(r)                      Ellipsoid([a, b, c])  (closest point by root finding)
//   Box([sx, sy, sz])  full size   Cylinder(r, h)        Cone(r_bottom, h, r_top = 0)
//   Torus(R, r) in the xz plane    HexPrism(r, h): corners at distance r, two on the x axis
//   Polygon(vertices, thickness): a planar polygon extruded symmetrically along its normal
//   HalfSpace(n, offset): n.p <= offset (unbounded: only useful intersected with another shape)

#include "voxelize/Shape.h"

#include <vector>

namespace volt {

using openvdb::BBoxd;
using openvdb::Vec3d;

class Sphere final : public Shape {
public:
    explicit Sphere(double radius);
    double signedDistance(const Vec3d& p) const override { return p.length() - radius_; }
    BBoxd boundsWS() const override;
    double radius() const { return radius_; }

private:
    double radius_;
};

class Ellipsoid final : public Shape {
public:
    explicit Ellipsoid(const Vec3d& radii);
    double signedDistance(const Vec3d& p) const override;
    BBoxd boundsWS() const override { return {-radii_, radii_}; }

private:
    Vec3d radii_;
};

class Box final : public Shape {
public:
    explicit Box(const Vec3d& size);
    double signedDistance(const Vec3d& p) const override;
    BBoxd boundsWS() const override { return {-half_, half_}; }

private:
    Vec3d half_;
};

class Cylinder final : public Shape {
public:
    Cylinder(double radius, double height);
    double signedDistance(const Vec3d& p) const override;
    BBoxd boundsWS() const override;

private:
    double radius_, halfHeight_;
};

class Cone final : public Shape {
public:
    Cone(double bottomRadius, double height, double topRadius);
    double signedDistance(const Vec3d& p) const override;
    BBoxd boundsWS() const override;

private:
    double r0_, r1_, halfHeight_;
};

class Torus final : public Shape {
public:
    Torus(double majorRadius, double minorRadius);
    double signedDistance(const Vec3d& p) const override;
    BBoxd boundsWS() const override;

private:
    double major_, minor_;
};

class HexPrism final : public Shape {
public:
    HexPrism(double radius, double height);
    double signedDistance(const Vec3d& p) const override;
    BBoxd boundsWS() const override;

private:
    double radius_, halfHeight_;
};

class Polygon final : public Shape {
public:
    /// Throws std::invalid_argument for fewer than 3 vertices, a degenerate or non-planar polygon.
    Polygon(const std::vector<Vec3d>& vertices, double thickness);
    double signedDistance(const Vec3d& p) const override;
    BBoxd boundsWS() const override { return bounds_; }

private:
    std::vector<openvdb::Vec2d> outline_;  ///< in the plane's frame
    Vec3d origin_, u_, v_, normal_;
    double halfThickness_;
    BBoxd bounds_;
};

class HalfSpace final : public Shape {
public:
    HalfSpace(const Vec3d& normal, double offset);
    double signedDistance(const Vec3d& p) const override { return normal_.dot(p) - offset_; }
    BBoxd boundsWS() const override;  ///< infinite on the open sides

private:
    Vec3d normal_;
    double offset_;
};

/// Exact signed distance from q to a simple polygon in the plane (negative inside, even-odd rule).
double polygonDistance(const std::vector<openvdb::Vec2d>& outline, const openvdb::Vec2d& q);
/// Throws std::invalid_argument unless `outline` is a simple polygon: at least 3 vertices, not
/// all on a line, and no two edges crossing or touching beyond the corner they share ("the
/// polygon's edges 1 and 3 cross: give its vertices in order around it"). Coordinates of any
/// finite size are measured without overflow.
void requireSimpleOutline(const std::vector<openvdb::Vec2d>& outline);

/// Exact distance combination of an extrusion: a 2D signed distance `d2` across the profile and
/// the signed distance `dAxis` to the slab along the axis.
double extrusionDistance(double d2, double dAxis);

}  // namespace volt
