#pragma once
// Volume-sampling filters: the density at a point is the fraction of a radially symmetric
// kernel of radius R (voxels) that lies inside the object. Near a locally planar surface at
// signed distance d (positive outside) this is a profile of d alone:
//   box      (uniform ball)   t = d/R:  (1 - t)^2 (2 + t) / 4
//   tent     (1 - r/R)        u = |d|/R: (1 - 2u + 2u^3 - u^4) / 2, mirrored for d < 0
//   gaussian (sigma = R/2)    0.5 - 0.5 erf(d / (sigma sqrt 2)) / erf(R / (sigma sqrt 2))
// All are 0.5 at d = 0, 1 for d <= -R and 0 for d >= R, so the band of fractional density is
// 2R voxels wide and the 0.5 isosurface is the surface.

#include <string>

namespace volt {

enum class FilterKind { Box, Tent, Gaussian };

struct Filter {
    FilterKind kind = FilterKind::Gaussian;
    double radius = 2.0;  ///< support radius in voxels

    /// Density for a signed distance given in voxels (negative inside).
    double density(double distanceVoxels) const;
    std::string name() const;
};

/// "box" | "tent" | "gaussian"; throws std::invalid_argument naming the choices otherwise.
FilterKind filterKindFromString(const std::string& name);

}  // namespace volt
