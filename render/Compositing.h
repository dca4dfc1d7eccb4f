#pragma once
// Front-to-back compositing of transfer-function samples: mode = "composite". Opacity is
// corrected for the step, rays end early once nearly opaque, and samples are shaded by the
// gradient (Eq. 5 in its low-albedo form) or not (Eq. 6). With a color grid (a baked texture)
// each sample's color comes from it; the transfer function still gives the opacity.

#include "render/SeenVolume.h"
#include "render/TransferFunction.h"

#include <optional>

namespace volt {

struct CompositeSettings {
    Interpolation interpolation = Interpolation::Trilinear;
    double stepVoxels = 0.5;  ///< the sampling step
    bool shaded = false;      ///< gradient shading with the scene's lights
    TransferFunction transfer;
};

class Compositing final : public SeenVolume {
public:
    Compositing(std::shared_ptr<const BrickField> field, const Affine& worldFromIndex,
                CompositeSettings settings, openvdb::Vec3SGrid::ConstPtr color = nullptr);

    VolumeSegment integrate(const Ray& ray, double tEnd, const std::vector<Light>& lights,
                            const Vec3& ambient) const override;
    /// Where lanesPay() (util/CpuPath.h) and each sample's color is the transfer function's
    /// (unshaded, no color grid, trilinear over copied bricks), the rays whose part in the volume
    /// is one stretch are composited together, one in each vector lane (render/CompositeLanes.cpp);
    /// the others, and every ray elsewhere, one at a time.
    void integratePacket(const Ray* rays, const double* tEnd, int n, const std::vector<Light>& lights,
                         const Vec3& ambient, VolumeSegment* seen) const override;
    /// The lanes sample the bricks' copies: for a volume composited there, copies of up to this
    /// many bytes (BrickField::kCopyBytes elsewhere). mricron's ch2better (289x361x309, 185 MB of
    /// copies) composited 600x600 in 0.55 s instead of 0.68, its memory 232 MB instead of 133.
    static constexpr std::size_t kLaneCopyBytes = std::size_t(256) << 20;
    void collect(const Ray& ray, double tEnd, MixParts& parts) const override;

    /// For compositing with other volumes (render/VolumeMix.h): the parts of the ray in the
    /// volume before tEnd that the cut planes keep...
    Spans spans(const Ray& ray, double tEnd) const;
    /// ... what [t0, t1] (within one of them) adds ...
    VolumeSegment compositeOver(const Ray& ray, double t0, double t1, const std::vector<Light>& lights,
                                const Vec3& ambient) const;
    /// ... and single samples, where another volume overlaps.
    class Sampler {
    public:
        Sampler(const Compositing& volume, const Ray& ray);
        /// The sampling step, in units of t.
        double step() const;
        /// Extinction per unit of t at ray parameter t, and the sample's color.
        double operator()(double t, const std::vector<Light>& lights, const Vec3& ambient, Vec3& color) const;

    private:
        const Compositing& p_;
        const Ray& ray_;
        openvdb::Vec3d o_, d_;
        double speed_;
        std::optional<openvdb::Vec3SGrid::ConstAccessor> colors_;
    };

private:
    VolumeSegment composite(const Ray& ray, const openvdb::Vec3d& o, const openvdb::Vec3d& d, double t0,
                            double t1, const std::vector<Light>& lights, const Vec3& ambient) const;
    /// composite() over [t0[k], t1[k]] of the n <= kPacket rays o[k] + d[k] t (index space), in
    /// AVX-512 lanes: unshaded, no color grid, trilinear over copied bricks only.
    void compositeLanes(const openvdb::Vec3d* o, const openvdb::Vec3d* d, const double* t0, const double* t1,
                        int n, VolumeSegment* seen) const;
    /// integrate()'s sum over the ray's stretches in the volume.
    VolumeSegment integrateSpans(const Ray& ray, const Spans& spans, const openvdb::Vec3d& o,
                                 const openvdb::Vec3d& d, const std::vector<Light>& lights,
                                 const Vec3& ambient) const;
    /// The interpolated value at an index-space point.
    double valueAt(const openvdb::Vec3d& p) const;
    /// A sample's color: the transfer function's or the color grid's, shaded where asked.
    Vec3 colorAt(const Ray& ray, const openvdb::Vec3d& p, double t, const Vec3& transferColor,
                 const std::optional<openvdb::Vec3SGrid::ConstAccessor>& colors, const std::vector<Light>& lights,
                 const Vec3& ambient) const;
    double sampleAt(const Ray& ray, const openvdb::Vec3d& p, double t, double speed,
                    const std::optional<openvdb::Vec3SGrid::ConstAccessor>& colors,
                    const std::vector<Light>& lights, const Vec3& ambient, Vec3& color) const;

    CompositeSettings settings_;
};

}  // namespace volt
