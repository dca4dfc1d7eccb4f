#pragma once
// A solid given by a signed distance (negative inside), in world units. The voxelizer needs only
// that |distance| never exceeds the true distance to the surface by more than the filter band
// allows and that it is 1-Lipschitz, so that whole blocks can be classified from their center.

#include <openvdb/Types.h>

#include <memory>

namespace volt {

class Shape {
public:
    virtual ~Shape() = default;
    virtual double signedDistance(const openvdb::Vec3d& pWS) const = 0;
    /// A box that contains the whole solid.
    virtual openvdb::BBoxd boundsWS() const = 0;
};

using ShapePtr = std::shared_ptr<const Shape>;

}  // namespace volt
