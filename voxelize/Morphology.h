#pragma once
// Traced neuron morphologies (SWC, NeuroMorpho.org's standard format) and their solid: the union
// of the tapered segments between each point and its parent - round cones, the convex hull of
// the two points' spheres - each with an exact signed distance. The union's distance is exact
// outside and a bound inside, where segments overlap (what the band sampler needs, Shape.h).
//
//   volt::Morphology cell = volt::readSwc("cell.swc");
//   volt::MorphologyShape shape(cell, /*minRadius=*/0.5);
//   volt::Volume v = volt::sampleShape(shape, {.voxelSize = 1.0});
//
// An SWC line is "id type x y z radius parent": ids whole numbers, parent -1 (or any negative)
// for a root; parents may come after their children; '#' starts a comment.

#include "voxelize/Shape.h"

#include <filesystem>
#include <vector>

namespace volt {

struct MorphologyPoint {
    openvdb::Vec3d position;
    double radius = 0.0;
    int type = 0;      ///< SWC's: 1 soma, 2 axon, 3 dendrite, 4 apical dendrite, ...
    long parent = -1;  ///< index into Morphology::points, -1 for a root
};

struct Morphology {
    std::vector<MorphologyPoint> points;
    /// Roots: points without a parent (one a tree).
    std::size_t trees() const;
    /// The summed length of the segments between points and their parents.
    double length() const;
    /// The box of the points' spheres (their radii as traced).
    openvdb::BBoxd bounds() const;
};

/// Throws MeshError "path:line:col: what" for a malformed line, "path: what" for a missing
/// parent, a repeated id or no points.
Morphology readSwc(const std::filesystem::path& path);

/// The round cone from sphere (a, ra) to sphere (b, rb): exact signed distance of p.
double roundConeDistance(const openvdb::Vec3d& p, const openvdb::Vec3d& a, double ra, const openvdb::Vec3d& b,
                         double rb);

class MorphologyShape final : public Shape {
public:
    /// Radii below `minRadius` are raised to it, so that neurites thinner than a voxel stay
    /// visible at the 0.5 surface. Throws std::invalid_argument when no point has a radius.
    MorphologyShape(const Morphology& cell, double minRadius);
    double signedDistance(const openvdb::Vec3d& p) const override;
    openvdb::BBoxd boundsWS() const override { return nodes_.front().box; }
    /// How many points had their radius raised to the minimum.
    std::size_t thickened() const { return thickened_; }
    /// At least the surface's area: how many voxels its band will take.
    double areaBound() const;

private:
    struct Segment {
        openvdb::Vec3d a, b;
        double ra, rb;
    };
    struct Node {  // a bounding volume hierarchy: leaves hold segments [first, first + count)
        openvdb::BBoxd box;
        std::uint32_t first = 0, count = 0, right = 0;  // inner nodes: count 0, left child next
    };
    void build(std::uint32_t first, std::uint32_t count);

    std::vector<Segment> segments_;
    std::vector<Node> nodes_;
    std::size_t thickened_ = 0;
};

}  // namespace volt
