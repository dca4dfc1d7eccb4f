#pragma once
// Space cut into bricks of one volume's content, for rendering across processes that each hold
// one (api/Distributed.h, Distribute::Bricks), and the parts of a ray put back together.
//
//   std::vector<volt::Brick> bricks = volt::cutIntoBricks(field.grid(), 4);   // 4 of equal leaves
//   bricks[rank].cut(indexFromWorld, ray);          // the ray's part in this rank's brick
//   volt::RayPart whole = volt::mergeParts(parts, 4, volt::PartsMerge::InDepthOrder);
//
// The cuts are planes of the volume's index space at multiples of 8 (its leaves' faces, and so
// also its macrocells' and bricks' - render/BrickField.h), extended across all of space: each
// brick is a box whose outer faces are at infinity, so that every point of the scene, geometry
// and other volumes too, is in one brick. A ray's parts in the bricks are disjoint stretches of
// it, each with the same samples, macrocell by macrocell, as the whole ray has there.

#include "render/Ray.h"
#include "render/Scene.h"
#include "render/SeenVolume.h"
#include "volume/Affine.h"

#include <openvdb/openvdb.h>

#include <string>
#include <vector>

namespace volt {

/// A box of a volume's index space (infinite where it reaches the outside).
struct Brick {
    openvdb::Vec3d lo, hi;
    std::size_t leaves = 0;  ///< the volume's leaves in it: its stored content

    /// Cuts the world-space ray to its part in the brick (tMin, tMax); an empty part has
    /// tMin >= tMax. indexFromWorld: the volume's.
    void cut(const Affine& indexFromWorld, Ray& ray) const;
};

/// n bricks of about equal numbers of the grid's leaves: a k-d tree of cuts, each across the
/// widest extent of its leaves, between leaves. Fewer than n where the grid has fewer leaves
/// than n (one brick for a grid without any).
std::vector<Brick> cutIntoBricks(const openvdb::FloatGrid& grid, int n);

/// A scene's bricks: the volume with the most leaves cut into n (fewer where it has fewer leaves),
/// and how the parts of a ray are merged.
struct BrickPlan {
    std::vector<Brick> bricks;
    Affine indexFromWorld;  ///< the cut volume's
    std::string volume;     ///< its name, for messages
    PartsMerge merge = PartsMerge::InDepthOrder;
};
/// Throws std::runtime_error naming what bricks cannot render, prefixed by `label` (the scene
/// file): rays that leave a brick (shadows, reflection, refraction), adaptive sampling (its
/// second pass needs the merged first), an average projection (it needs the whole ray), a
/// maximum or minimum projection with anything else seen (it is merged by value), no volume.
BrickPlan planBricks(const Scene& scene, int n, const std::string& label);

/// One sample's part of a ray, as the process that rendered it saw it: its light (background
/// left out), the fraction of what lies behind that shows through it, where the part begins,
/// and for a point projection merged by value its key (SampleSeen::key).
struct RayPart {
    float color[3] = {0.0f, 0.0f, 0.0f};
    float through = 1.0f;
    float tIn = 0.0f;
    float key = 0.0f;
};

/// The whole ray from its n parts: front to back in order of tIn, or (ByValue) the part whose
/// key is greatest, the nearer of two ties.
RayPart mergeParts(const RayPart* parts, int n, PartsMerge merge);

}  // namespace volt
