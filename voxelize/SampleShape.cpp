#include "voxelize/SampleShape.h"

#include "util/InputChecks.h"
#include "voxelize/BandSampler.h"

#include <cmath>
#include <stdexcept>

namespace volt {
namespace {

// A shape seen by the band sampler: density is the filter's profile of the signed distance.
struct ShapeField {
    static constexpr bool kHasColor = false;
    const Shape& shape;
    const Filter& filter;
    double voxelSize;

    struct Probe {
        double distance, signedDistance;
    };
    Probe probe(const openvdb::Vec3d& p) const {
        const double d = shape.signedDistance(p);
        return {std::abs(d) / shape.lipschitz(), d};  // a bound on the distance, for classifying
    }
    bool inside(const openvdb::Vec3d&, const Probe& q) const { return q.signedDistance < 0.0; }
    BandVoxel voxel(const openvdb::Vec3d&, const Probe& q) const {
        return {static_cast<float>(filter.density(q.signedDistance / voxelSize))};
    }
};

}  // namespace

openvdb::CoordBBox bandBoxIS(const openvdb::BBoxd& boundsWS, double voxelSize, double marginVoxels,
                             double maxVoxels) {
    openvdb::CoordBBox box;
    double voxels = 1.0;
    for (int a = 0; a < 3; ++a) {
        if (!std::isfinite(boundsWS.min()[a]) || !std::isfinite(boundsWS.max()[a]))
            throw std::invalid_argument("the model is unbounded: intersect a halfspace with a bounded shape");
        const double lo = std::floor(boundsWS.min()[a] / voxelSize - marginVoxels);
        const double hi = std::ceil(boundsWS.max()[a] / voxelSize + marginVoxels);
        voxels *= hi - lo + 1.0;
        if (!(std::abs(lo) < 1e9 && std::abs(hi) < 1e9) || !(voxels <= maxVoxels))
            throw std::invalid_argument("the model spans more voxels than a grid can index at voxel size " +
                                        shortNumber(voxelSize) + "; use a larger voxel size");
        box.min()[a] = static_cast<int>(lo);
        box.max()[a] = static_cast<int>(hi);
    }
    return box;
}

Volume sampleShape(const Shape& shape, const SampleSettings& settings) {
    const double h = settings.voxelSize;
    requireVoxelSize(h);
    BandSettings band;
    band.voxelSize = h;
    band.filter = settings.filter;
    band.boxIS = bandBoxIS(shape.boundsWS(), h, settings.filter.radius + 1.0, settings.maxVoxels);

    Volume volume;
    sampleBand(ShapeField{shape, settings.filter, h}, band, volume, "voxelize");
    return volume;
}

}  // namespace volt
