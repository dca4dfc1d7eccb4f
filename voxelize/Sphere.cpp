#include "voxelize/Sphere.h"

#include <stdexcept>

namespace volt {

Sphere::Sphere(double radius) : radius_(radius) {
    if (!(radius > 0.0)) throw std::invalid_argument("sphere radius must be positive");
}

openvdb::BBoxd Sphere::boundsWS() const {
    return openvdb::BBoxd(openvdb::Vec3d(-radius_), openvdb::Vec3d(radius_));
}

}  // namespace volt
