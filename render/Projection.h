#pragma once
// Classes 3, 4 and 5 of the paper: a volume seen through, not as a surface.
//   Maximum / Minimum  the largest (smallest) value along the ray - nearest: voxel by voxel, the
//                      point where the ray enters the extreme voxel; trilinear: each cell's
//                      cubic maximized exactly; the nearer of two ties. Both search in ray
//                      order, passing over every macrocell (block of the field's pyramid, on
//                      long rays) and cell whose bound is below a value the ray takes - where
//                      the previous ray peaked - or below the extreme so far;
//   Average            the mean value over the segment (exact: voxel lengths, or the integral of
//                      each cell's cubic);
//   Composite          front-to-back compositing of transfer-function samples, opacity corrected
//                      for the step, early termination, optional gradient shading (Eq. 5 in its
//                      low-albedo form) or none (Eq. 6).
// The segment is the ray inside the volume's active bounds and before `tEnd` (D_min, the closest
// surface: the early stop of Fig. 5b). The projected value becomes color and opacity through the
// transfer function; what lies behind is seen through 1 - opacity (Eq. 3).

#include "volume/Affine.h"
#include "render/BrickField.h"
#include "render/ClipPlanes.h"
#include "render/Interpolation.h"
#include "render/Object.h"
#include "render/Light.h"
#include "render/TransferFunction.h"

#include <memory>
#include <optional>
#include <vector>

namespace volt {

enum class ProjectionMode { Maximum, Minimum, Average, Composite };

struct ProjectionSettings {
    ProjectionMode mode = ProjectionMode::Maximum;
    Interpolation interpolation = Interpolation::Trilinear;
    double stepVoxels = 0.5;  ///< composite sampling step
    bool shaded = false;      ///< composite: gradient shading with the scene's lights
    TransferFunction transfer;
};

/// What a volume adds along a segment: light toward the ray's origin (weighted by its own
/// opacity) and the opacity with which it hides what lies behind.
struct VolumeSegment {
    Vec3 color{0.0};
    double alpha = 0.0;
};

/// Front-to-back compositing: each sample or segment added is seen through those before it.
struct FrontToBack {
    Vec3 color{0.0};
    double through = 1.0;  ///< the fraction of what lies behind that still shows
    /// A sample of color c (not premultiplied) and opacity a.
    void add(const Vec3& c, double a) { color += c * (through * a), through *= 1.0 - a; }
    void add(const VolumeSegment& s) { color += s.color * through, through *= 1.0 - s.alpha; }
    VolumeSegment result() const { return {color, 1.0 - through}; }
};

class Projection {
public:
    /// With a color grid (a baked texture, texture/Bake.h), colors come from it (trilinear, or
    /// the voxel's own with nearest reconstruction) at the extreme's point (Maximum, Minimum) or
    /// at each composited sample; the transfer function still gives the opacity, and the
    /// average's color.
    Projection(std::shared_ptr<const BrickField> field, const Affine& worldFromIndex,
               ProjectionSettings settings, openvdb::Vec3SGrid::ConstPtr color = nullptr);

    /// The contribution of the segment of `ray` in the volume before tEnd.
    VolumeSegment integrate(const Ray& ray, double tEnd, const std::vector<Light>& lights,
                            const Vec3& ambient) const;
    /// Maximum, Minimum or Average: the projected value and, for the extremes, the t where it
    /// lies (the average: where the ray enters). False when the ray misses the volume.
    bool project(const Ray& ray, double tEnd, double& value, double& tAt) const;
    /// What the projected value shows: its color times its opacity, and the opacity.
    VolumeSegment projected(const Ray& ray, double value, double tAt) const;

    /// Composite: the parts of the ray in the volume before tEnd that the cut planes keep...
    Spans spans(const Ray& ray, double tEnd) const;
    /// ... what [t0, t1] (within one of them) adds ...
    VolumeSegment compositeOver(const Ray& ray, double t0, double t1, const std::vector<Light>& lights,
                                const Vec3& ambient) const;
    /// ... and single samples, for compositing where another volume overlaps (render/VolumeMix.h).
    class Sampler {
    public:
        Sampler(const Projection& projection, const Ray& ray);
        /// The sampling step, in units of t.
        double step() const;
        /// Extinction per unit of t at ray parameter t, and the sample's color.
        double operator()(double t, const std::vector<Light>& lights, const Vec3& ambient, Vec3& color) const;

    private:
        const Projection& p_;
        const Ray& ray_;
        openvdb::Vec3d o_, d_;
        double speed_;
        std::optional<openvdb::Vec3SGrid::ConstAccessor> colors_;
    };
    bool composites() const { return settings_.mode == ProjectionMode::Composite; }
    openvdb::BBoxd boundsWS() const { return boundsWS_; }

    std::string name;
    Effects effects;
    ClipPlanes clip;  ///< parts cut away

private:
    /// The ray in index space and the parts of it in the volume, before tEnd, that clip keeps.
    Spans segments(const Ray& ray, double tEnd, openvdb::Vec3d& o, openvdb::Vec3d& d) const;
    double extreme(const openvdb::Vec3d& o, const openvdb::Vec3d& d, double t0, double t1, double& tAt) const;
    double average(const openvdb::Vec3d& o, const openvdb::Vec3d& d, double t0, double t1) const;
    VolumeSegment composite(const Ray& ray, const openvdb::Vec3d& o, const openvdb::Vec3d& d, double t0,
                            double t1, const std::vector<Light>& lights, const Vec3& ambient) const;
    double sampleAt(const Ray& ray, const openvdb::Vec3d& p, double t, double speed,
                    const std::optional<openvdb::Vec3SGrid::ConstAccessor>& colors,
                    const std::vector<Light>& lights, const Vec3& ambient, Vec3& color) const;

    /// The color grid's color at an index-space point, reconstructed as the density is.
    Vec3 gridColor(const openvdb::Vec3SGrid::ConstAccessor& colors, const openvdb::Vec3d& pIS) const;

    std::shared_ptr<const BrickField> field_;
    Affine indexFromWorld_;
    ProjectionSettings settings_;
    bool nearest_;  ///< settings_.interpolation is Nearest
    openvdb::Vec3SGrid::ConstPtr color_;
    openvdb::CoordBBox voxels_;     ///< the active voxels
    openvdb::Vec3d boxLo_, boxHi_;  ///< the segment's bounds, index space
    openvdb::BBoxd boundsWS_;
};

}  // namespace volt
