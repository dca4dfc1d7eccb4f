#include "volume/Affine.h"

#include <cmath>
#include <stdexcept>

namespace volt {

Affine Affine::inverse() const {
    const double det = linear.det();
    if (!(std::abs(det) >= 1e-300) || !std::isfinite(det))
        throw std::invalid_argument("singular or non-finite transform");
    const openvdb::Mat3d inv = linear.inverse();
    return {inv, -(inv * offset)};
}

openvdb::BBoxd Affine::applyToBox(const openvdb::BBoxd& box) const {
    openvdb::BBoxd out;
    for (int c = 0; c < 8; ++c)
        out.expand(
            apply(openvdb::Vec3d(c & 1 ? box.max()[0] : box.min()[0], c & 2 ? box.max()[1] : box.min()[1],
                                 c & 4 ? box.max()[2] : box.min()[2])));
    return out;
}

Affine Affine::rotation(const openvdb::Vec3d& degrees) {
    auto axisRotation = [](int axis, double degrees) {
        // Whole turns first: 1e308 degrees times pi would overflow to infinity.
        const double a = std::fmod(degrees, 360.0) * M_PI / 180.0, c = std::cos(a), s = std::sin(a);
        openvdb::Mat3d r = openvdb::Mat3d::identity();
        const int u = (axis + 1) % 3, v = (axis + 2) % 3;
        r(u, u) = c, r(u, v) = -s, r(v, u) = s, r(v, v) = c;
        return r;
    };
    return {axisRotation(2, degrees[2]) * axisRotation(1, degrees[1]) * axisRotation(0, degrees[0]),
            openvdb::Vec3d(0.0)};
}

Affine Affine::scaling(const openvdb::Vec3d& factors) {
    openvdb::Mat3d s = openvdb::Mat3d::zero();
    s(0, 0) = factors[0], s(1, 1) = factors[1], s(2, 2) = factors[2];
    return {s, openvdb::Vec3d(0.0)};
}

Affine Affine::fromTRS(const openvdb::Vec3d& translate, const openvdb::Vec3d& rotateDegrees,
                       const openvdb::Vec3d& scale) {
    return {rotation(rotateDegrees).linear * scaling(scale).linear, translate};
}

openvdb::Mat4d Affine::toMat4() const {
    openvdb::Mat4d m = openvdb::Mat4d::identity();
    for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) m(j, i) = linear(i, j);
        m(3, i) = offset[i];
    }
    return m;
}

Affine Affine::fromTransform(const openvdb::math::Transform& xform) {
    if (!xform.isLinear()) throw std::invalid_argument("only linear grid transforms are supported");
    Affine a;
    a.offset = xform.indexToWorld(openvdb::Vec3d(0.0));
    for (int j = 0; j < 3; ++j) {
        openvdb::Vec3d e(0.0);
        e[j] = 1.0;
        const openvdb::Vec3d col = xform.indexToWorld(e) - a.offset;
        for (int i = 0; i < 3; ++i) a.linear(i, j) = col[i];
    }
    return a;
}

}  // namespace volt
