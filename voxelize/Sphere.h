#pragma once
// A sphere centered at the origin: exact signed distance |p| - r.

#include "voxelize/Shape.h"

namespace volt {

class Sphere final : public Shape {
public:
    explicit Sphere(double radius);
    double signedDistance(const openvdb::Vec3d& pWS) const override { return pWS.length() - radius_; }
    openvdb::BBoxd boundsWS() const override;
    double radius() const { return radius_; }

private:
    double radius_;
};

}  // namespace volt
