#pragma once
// A solid given by a signed distance (negative inside), in world units. The voxelizer needs only
// that it is zero on the surface, near the true distance across the filter's band, and Lipschitz
// with the constant lipschitz() says (1 for an exact distance or a lower bound), so that whole
// blocks can be classified from their center.

#include <openvdb/Types.h>

#include <memory>
#include <stdexcept>
#include <string>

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
    /// How many shapes one signedDistance() evaluates, this one included: an operand used twice
    /// counts twice, so that a model that reuses a binding is seen for what it costs a voxel.
    virtual double evaluations() const { return 1.0; }

    /// The most evaluations a shape may take for one distance: composite shapes throw
    /// std::invalid_argument past it (27 lines of b_i = blend(b_(i-1), b_(i-1), r) are 2^27).
    static constexpr double kMostEvaluations = 1e6;
};

/// 1 + the operands' evaluations, or std::invalid_argument "WHAT would evaluate N ... " past
/// Shape::kMostEvaluations: for composite shapes (and profiles) to count themselves.
template <typename Operands>
double compositeEvaluations(const Operands& operands, const char* what) {
    double n = 1.0;
    for (const auto& o : operands) n += o->evaluations();
    if (n > Shape::kMostEvaluations)
        throw std::invalid_argument(std::string(what) + " would evaluate " + std::to_string(static_cast<long long>(n)) +
                                    " shapes for each distance, more than 1000000 (a binding used twice counts "
                                    "twice: a loop of copies costs less)");
    return n;
}

using ShapePtr = std::shared_ptr<const Shape>;

}  // namespace volt
