#pragma once
// An affine map p -> L p + t (column vectors), for world/object/index changes of frame.
//
//   Affine worldFromObject = Affine::fromTRS(translate, rotateDegrees, scale);
//   Affine indexFromWorld = (worldFromObject * objectFromIndex).inverse();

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

    Affine operator*(const Affine& rhs) const { return {linear * rhs.linear, linear * rhs.offset + offset}; }
    Affine inverse() const;

    /// Scale first, then rotate about x, y, z in that order (degrees), then translate.
    static Affine fromTRS(const openvdb::Vec3d& translate, const openvdb::Vec3d& rotateDegrees,
                          const openvdb::Vec3d& scale);
    /// The index-to-world map of an OpenVDB linear transform.
    static Affine fromTransform(const openvdb::math::Transform& xform);
};

}  // namespace volt
