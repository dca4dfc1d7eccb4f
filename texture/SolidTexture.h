#pragma once
// Solid textures: a color at every point of an object's own space, computed once and baked into
// the volume's color grid (texture/Bake.h) so that rendering needs no texture mapping.
//
//   volt::SolidTexturePtr t = volt::parseTexture(volt::lang::inlineSource("marble(scale = 4)"));
//   openvdb::Vec3d rgb = t->color(point, density);

#include <openvdb/openvdb.h>

#include <memory>
#include <vector>

namespace volt {

class SolidTexture {
public:
    virtual ~SolidTexture() = default;
    /// The linear RGB color at object-space point p, where the volume's value is `value` (the
    /// density, the scanned value, or the signed distance of a level set).
    virtual openvdb::Vec3d color(const openvdb::Vec3d& p, double value) const = 0;
    /// How many textures one color() evaluates, this one included: a texture used twice in a mix
    /// counts twice, so that a chain of mixes that reuses its operands is seen for what it costs.
    virtual double evaluations() const { return 1.0; }

    /// The most evaluations a texture may take at a point: the composers throw
    /// std::invalid_argument past it (a 30-line chain of mix(t, t, t) is 3^30).
    static constexpr double kMostEvaluations = 100000.0;
};
using SolidTexturePtr = std::shared_ptr<const SolidTexture>;

/// Colors evenly spaced over [0, 1], linearly interpolated; t is clamped.
struct ColorRamp {
    std::vector<openvdb::Vec3d> colors;  ///< at least one
    openvdb::Vec3d at(double t) const;
};

}  // namespace volt
