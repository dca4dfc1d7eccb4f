#pragma once
// Class 2 of the paper: the isosurface of a volume. With nearest interpolation, the first voxel
// (a cube about its sample) beyond the isovalue, hit where the ray enters it - the staircase of
// nearest-neighbour reconstruction; with trilinear, found by one of two methods:
//   Bisection  trilinear interpolation sampled every stepVoxels (further where the macrocell's
//              slope bound proves no crossing is nearer), the first sign change refined by
//              regula falsi (Illinois) to a bracket of epsilonVoxels;
//   Analytic   trilinear, cell by cell: in each cell whose corners straddle the isovalue the
//              field along the ray is a cubic in t, split at its extrema into monotone pieces
//              and solved in the first that changes sign (Marmitt et al. 2004) - never misses a
//              thin feature that a step could jump over.
// The ray is carried into the grid's index space without renormalizing its direction, so t means
// the same in both spaces; coarse blocks and then macrocells whose value range excludes the
// isovalue are skipped whole. The march samples each macrocell from where the ray enters it to
// where it leaves, wherever the search begins or ends inside it (another object's hit nearer, a
// part of a ray rendered by one process of several: Ray::part), so that the surface found does
// not depend on where the search stops.

#include "volume/Affine.h"
#include "render/BrickField.h"
#include "render/CellWalk.h"
#include "render/ClipPlanes.h"
#include "render/Interpolation.h"
#include "render/Object.h"
#include "render/PacketWalk.h"

#include <limits>
#include <memory>

namespace volt {

enum class IsoMethod { Bisection, Analytic };

struct IsosurfaceSettings {
    Interpolation interpolation = Interpolation::Trilinear;
    IsoMethod method = IsoMethod::Bisection;  ///< trilinear's root finder
    double isovalue = 0.5;
    double stepVoxels = 0.5;      ///< sampling step along the ray, in voxels
    double epsilonVoxels = 1e-3;  ///< bisection stops when the bracket is this short
    bool insideAbove = true;      ///< density: inside where value > iso; level set: below
};

class Isosurface final : public Object {
public:
    /// `color`, when given, is a color grid in the same index space: the hit takes its trilinear
    /// value there (times the material color) instead of the material color.
    Isosurface(std::shared_ptr<const BrickField> field, const Affine& worldFromIndex,
               IsosurfaceSettings settings, openvdb::Vec3SGrid::ConstPtr color = nullptr);

    bool intersect(const Ray& ray, Hit& hit) const override { return intersectFrom(ray, hit, ray.tMin); }
    /// The rays' empty space walked once for the packet where they are coherent
    /// (render/PacketWalk.h), then each ray's march: in vector lanes, all of the packet's rays
    /// together, where lanesPay() (util/CpuPath.h) and the bricks are copied
    /// (render/IsosurfaceLanes.cpp), else each ray alone. The hits are intersect()'s from each
    /// ray's start.
    void intersectPacket(const Ray* rays, Hit* hits, const int* which, int count, bool* found) const override;
    void surface(const Ray& ray, Hit& hit) const override;
    openvdb::BBoxd boundsWS() const override { return boundsWS_; }

    /// The volume's field and where its index space lies (render/Bricks.h cuts it).
    const BrickField& field() const { return *field_; }
    const Affine& indexFromWorld() const { return indexFromWorld_; }

    ClipPlanes clip;  ///< parts cut away; a capping plane's cut face is a hit with part = its index

private:
    /// What the march keeps along one ray: its shortest stride, worked out once for all the
    /// macrocells it visits, and its last sample: a macrocell that starts where the previous one
    /// ended begins from it instead of sampling its entry again (a fifth of all samples).
    struct March {
        double minStride = 0.0;
        openvdb::Vec3d absD;  ///< the direction's components' magnitudes, for Block::alongRay
        double t = std::numeric_limits<double>::quiet_NaN();
        double f = 0.0;
    };
    /// intersect() looking no nearer than tStart (where the ray's walk may begin).
    bool intersectFrom(const Ray& ray, Hit& hit, double tStart) const;
    struct Span {
        double t0, t1;
    };
    /// The first crossing in [t0, t1] of a macrocell whose span on the whole ray is `whole` (which
    /// a march samples as the whole ray does). rate: the macrocell's bound on the field's change
    /// per unit of t along the ray (BrickField::Block::alongRay).
    bool findCrossing(const GridRay& ray, double t0, double t1, Span whole, bool anyHit, float rate, March& march,
                      double& tHit) const;
    /// Whether a block's value range leaves out the isovalue: no crossing in it, a walk passes
    /// over it.
    bool passesOver(const BrickField::Block& b) const {
        return b.lo > settings_.isovalue || settings_.isovalue > b.hi;
    }
    /// Whether intersectPacket marches its rays in vector lanes: trilinear bisection over copied
    /// bricks, nothing cut away.
    bool marchesInLanes() const;
    /// intersectPacket's march (render/IsosurfaceLanes.cpp): the count <= kBatch rays of `which`,
    /// in index space and clipped to the field's box in `inGrid`, each from start[k] on; hits and
    /// found set as intersectFrom() sets them.
    void marchLanes(const Ray* rays, Hit* hits, const int* which, int count, const PacketRay* inGrid,
                    const double* start, bool* found) const;
    /// The crossing in [ta, tb] (fa and fb: the field there less the isovalue, of opposite signs)
    /// to within epsilonVoxels.
    double refine(const GridRay& ray, double ta, double fa, double tb, double fb) const;
    /// The march over span; crossings at or before `after` or beyond `before` are not reported.
    bool bisection(const GridRay& ray, Span span, double after, double before, bool anyHit, float rate,
                   March& march, double& tHit) const;
    /// The span of the macrocell holding [tIn, tOut] on the ray, from tWhole on, in the field's box.
    Span macrocellSpan(const GridRay& ray, double tIn, double tOut, double tWhole) const;
    bool analytic(const GridRay& ray, double t0, double t1, bool anyHit, double& tHit) const;
    bool nearest(const GridRay& ray, double t0, double t1, double& tHit) const;
    /// Whether the point (index space) is inside the solid, as the interpolation sees it.
    bool solidAt(const openvdb::Vec3d& pIS) const;

    std::shared_ptr<const BrickField> field_;
    Affine indexFromWorld_;
    IsosurfaceSettings settings_;
    openvdb::Vec3SGrid::ConstPtr color_;
    openvdb::BBoxd boundsWS_;
};

}  // namespace volt
