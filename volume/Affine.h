#pragma once
// An affine map p -> L p + t (column vectors): Volt's one transform type, for a scene's object
// transforms, the .csg and texture languages' translate/rotate/scale, and changes of frame.
// OpenVDB's own types appear only where OpenVDB takes them (toMat4, fromTransform).
//
//   Affine worldFromObject = Affine::fromTRS(translate, rotateDegrees, scale);
//   Affine indexFromWorld = (worldFromObject * objectFromIndex).inverse();

#include <openvdb/math/BBox.h>
#include <openvdb/math/Mat3.h>
#include <openvdb/math/Transform.h>

namespace volt {

struct Affine {
    openvdb::Mat3d linear = openvdb::Mat3d::identity();
    openvdb::Vec3d offset{0.0};

    openvdb::Vec3d apply(const openvdb::Vec3d& p) const { return linear * p + offset; }
    openvdb::Vec3d applyLinear(const openvdb::Vec3d& v) const { return linear * v; }
    /// The gradient of f(p) = g(apply(p)) given g's gradient: L^T grad g.
    openvdb::Vec3d pullBackGradient(const openvdb::Vec3d& g) const { return linear.transpose() * g; }

    /// The box holding the map of `box` (of its eight corners).
    openvdb::BBoxd applyToBox(const openvdb::BBoxd& box) const;

    Affine operator*(const Affine& rhs) const { return {linear * rhs.linear, linear * rhs.offset + offset}; }
    Affine inverse() const;

    /// The one rotation convention: about x, then y, then z, by degrees, each counterclockwise
    /// seen from the axis's positive end.
    static Affine rotation(const openvdb::Vec3d& degrees);
    static Affine scaling(const openvdb::Vec3d& factors);
    static Affine translation(const openvdb::Vec3d& offset) { return {openvdb::Mat3d::identity(), offset}; }
    /// Scale first, then rotate (as rotation()), then translate.
    static Affine fromTRS(const openvdb::Vec3d& translate, const openvdb::Vec3d& rotateDegrees,
                          const openvdb::Vec3d& scale);
    /// The index-to-world map of an OpenVDB linear transform.
    static Affine fromTransform(const openvdb::math::Transform& xform);
    /// The same map as OpenVDB's 4x4 matrix (row vectors: p * M), for openvdb::math::Transform.
    openvdb::Mat4d toMat4() const;
};

}  // namespace volt
