#pragma once
// A solid given by a signed distance (negative inside), in world units. The voxelizer needs only
// that it is zero on the surface, near the true distance across the filter's band, and Lipschitz
// with the constant lipschitz() says (1 for an exact distance or a lower bound), so that whole
// blocks can be classified from their center.

#include <openvdb/Types.h>

#include <memory>

namespace volt {

class Shape {
public:
    virtual ~Shape() = default;
    virtual double signedDistance(const openvdb::Vec3d& pWS) const = 0;
    /// A box that contains the whole solid.
    virtual openvdb::BBoxd boundsWS() const = 0;
    /// How much faster than the true distance the value may change (a smooth blend's, a twisted
    /// extrusion's); |value| / lipschitz() never exceeds the true distance.
    virtual double lipschitz() const { return 1.0; }
};

using ShapePtr = std::shared_ptr<const Shape>;

}  // namespace volt
