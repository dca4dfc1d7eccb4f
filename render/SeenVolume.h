#pragma once
// A volume seen through, not as a surface: classes 3, 4 and 5 of the paper. Two families derive
// from it: point projections (render/PointProjection.h: the maximum, minimum or average along
// the ray, one value at one depth) and compositing (render/Compositing.h: transfer-function
// samples composited front to back). The segment is the ray inside the volume's active bounds,
// before `tEnd` (D_min, the closest surface: the early stop of Fig. 5b), less what the clip
// planes cut away. What lies behind is seen through 1 - opacity (Eq. 3).

#include "render/BrickField.h"
#include "render/ClipPlanes.h"
#include "render/Interpolation.h"
#include "render/Light.h"
#include "render/Object.h"
#include "volume/Affine.h"

#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace volt {

/// What a volume adds along a segment: light toward the ray's origin (weighted by its own
/// opacity) and the opacity with which it hides what lies behind.
struct VolumeSegment {
    Vec3 color{0.0};
    double alpha = 0.0;
    /// From a point projection: its value as PointProjection::mergeKey gives it (NaN otherwise).
    double key = std::numeric_limits<double>::quiet_NaN();
};

/// How the parts of one ray through a volume, rendered apart (render/Bricks.h), make the whole:
/// front to back in depth order (surfaces, compositing), by the greatest key (the maximum or
/// minimum along the ray), or not at all (the average needs the whole ray's samples).
enum class PartsMerge { InDepthOrder, ByValue, Not };

/// Front-to-back compositing: each sample or segment added is seen through those before it.
struct FrontToBack {
    Vec3 color{0.0};
    double through = 1.0;  ///< the fraction of what lies behind that still shows
    /// A sample of color c (not premultiplied) and opacity a.
    void add(const Vec3& c, double a) { color += c * (through * a), through *= 1.0 - a; }
    void add(const VolumeSegment& s) { color += s.color * through, through *= 1.0 - s.alpha; }
    VolumeSegment result() const { return {color, 1.0 - through}; }
};

class Compositing;

/// Several volumes along one ray, as render/VolumeMix.h mixes them: the points that point
/// projections put at a depth, the stretches that compositing volumes fill.
struct MixParts {
    struct Point {
        double t;
        VolumeSegment seen;
    };
    struct Stretch {
        double t0, t1;
        const Compositing* volume;
    };
    std::vector<Point> points;
    std::vector<Stretch> stretches;
};

class SeenVolume {
public:
    /// With a color grid (a baked texture, texture/Bake.h), colors come from it, reconstructed
    /// as the density is (trilinear, or the voxel's own with nearest reconstruction).
    SeenVolume(std::shared_ptr<const BrickField> field, const Affine& worldFromIndex,
               Interpolation interpolation, openvdb::Vec3SGrid::ConstPtr color);
    virtual ~SeenVolume() = default;

    /// The contribution of the segment of `ray` in the volume before tEnd, the volume alone.
    virtual VolumeSegment integrate(const Ray& ray, double tEnd, const std::vector<Light>& lights,
                                    const Vec3& ambient) const = 0;
    /// integrate() for each of n <= kBatch rays, ray r before tEnd[r], into seen[r]: the same
    /// results, where a volume may take the rays together (Compositing: in vector lanes).
    virtual void integratePacket(const Ray* rays, const double* tEnd, int n, const std::vector<Light>& lights,
                                 const Vec3& ambient, VolumeSegment* seen) const {
        for (int r = 0; r < n; ++r) seen[r] = integrate(rays[r], tEnd[r], lights, ambient);
    }
    /// What the volume puts on `ray` before tEnd, for mixing with others.
    virtual void collect(const Ray& ray, double tEnd, MixParts& parts) const = 0;
    virtual PartsMerge partsMerge() const { return PartsMerge::InDepthOrder; }
    /// The volume's field and where its index space lies (render/Bricks.h cuts it).
    const BrickField& field() const { return *field_; }
    const Affine& indexFromWorld() const { return indexFromWorld_; }

    openvdb::BBoxd boundsWS() const { return boundsWS_; }

    std::string name;
    Effects effects;
    ClipPlanes clip;  ///< parts cut away

protected:
    /// The ray in index space (o + d t, t world distance) and its parts in the volume, before
    /// tEnd, that clip keeps.
    Spans segments(const Ray& ray, double tEnd, openvdb::Vec3d& o, openvdb::Vec3d& d) const;
    /// The color grid's color at an index-space point.
    Vec3 gridColor(const openvdb::Vec3SGrid::ConstAccessor& colors, const openvdb::Vec3d& pIS) const;

    std::shared_ptr<const BrickField> field_;
    Affine indexFromWorld_;
    bool nearest_;  ///< nearest-voxel reconstruction, not trilinear
    openvdb::Vec3SGrid::ConstPtr color_;
    openvdb::CoordBBox voxels_;  ///< the active voxels

private:
    openvdb::Vec3d boxLo_, boxHi_;  ///< the segment's bounds, index space
    openvdb::BBoxd boundsWS_;
};

}  // namespace volt
