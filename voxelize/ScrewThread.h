#pragma once
// A helically threaded rod along +y, centered at the origin: ISO 60-degree flanks, crest and root
// flats in the ratio 1 : 2, right-handed.
//
//   Thread(radius = 10, pitch = 1.5, height = 40)        // depth defaults to 0.541 pitch (ISO)
//
// Distance: exact in the meridian plane through the point (the thread's profile is a polyline
// there); the helix's lead adds a relative error of about (pitch / (2 pi radius))^2 * 3 / 4,
// under 0.1% of the distance for pitches below a radius. The ends are the slab |y| <= h / 2,
// combined by max, which is exact inside and a lower bound outside near the rims.

#include "voxelize/Shape.h"

#include <optional>

namespace volt {

class ScrewThread final : public Shape {
public:
    /// No depth means the ISO depth 5/8 * 0.866 * pitch; a depth given must be positive.
    ScrewThread(double radius, double pitch, double height, std::optional<double> depth = std::nullopt);
    double signedDistance(const openvdb::Vec3d& p) const override;
    openvdb::BBoxd boundsWS() const override;

    double majorRadius() const { return major_; }
    double minorRadius() const { return major_ - depth_; }
    double pitch() const { return pitch_; }

private:
    double major_, pitch_, halfHeight_, depth_;
    double rootHalf_, flank_, crest_;  ///< widths along the axis within one pitch
};

}  // namespace volt
