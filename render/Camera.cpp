#include "render/Camera.h"

#include <cmath>

namespace volt {

Camera::Camera(const CameraDesc& desc, int width, int height)
    : type_(desc.type), eye_(desc.eye), width_(width), height_(height) {
    forward_ = (desc.lookAt - desc.eye).unitSafe();
    right_ = forward_.cross(desc.up).unitSafe();
    up_ = right_.cross(forward_);
    halfHeight_ = type_ == CameraDesc::Type::Perspective ? std::tan(0.5 * desc.fovDegrees * M_PI / 180.0)
                                                         : 0.5 * desc.height;
    halfWidth_ = halfHeight_ * double(width) / double(height);
}

Ray Camera::generate(double rasterX, double rasterY) const {
    const double u = (2.0 * rasterX / width_ - 1.0) * halfWidth_;
    const double v = (1.0 - 2.0 * rasterY / height_) * halfHeight_;
    Ray ray;
    if (type_ == CameraDesc::Type::Perspective) {
        ray.origin = eye_;
        ray.dir = (forward_ + right_ * u + up_ * v).unit();
    } else {
        ray.origin = eye_ + right_ * u + up_ * v;
        ray.dir = forward_;
    }
    return ray;
}

}  // namespace volt
