#pragma once
// Volume-sampling filters: the density at a point is the fraction of a radially symmetric
// kernel of radius R (voxels) that lies inside the object. Near a locally planar surface at
// signed distance d (positive outside) this is a profile of d alone:
//   box      (uniform ball)   t = d/R:  (1 - t)^2 (2 + t) / 4
//   tent     (1 - r/R)        u = |d|/R: (1 - 2u + 2u^3 - u^4) / 2, mirrored for d < 0
//   gaussian (sigma = R/2)    0.5 - 0.5 erf(d / (sigma sqrt 2)) / erf(R / (sigma sqrt 2))
// All are 0.5 at d = 0, 1 for d <= -R and 0 for d >= R, so the band of fractional density is
// 2R voxels wide and the 0.5 isosurface is the surface.
//
// The default, box of radius 3, is the narrowest that keeps the gradient normals of a sphere of
// radius 20 voxels within 0.5 degrees on average under trilinear reconstruction (bench/
// FilterAccuracy.cpp prints the table: box 3 gives RMS 0.009 voxels, mean normal error 0.40
// degrees, max 0.62; gaussian 3 gives 0.70 degrees mean, tent 3 0.93). Because the density is a
// profile of the exact distance, a wider filter does not move the 0.5 surface; it costs memory.

#include <string>

namespace volt {

enum class FilterKind { Box, Tent, Gaussian };

struct Filter {
    FilterKind kind = FilterKind::Box;
    double radius = 3.0;  ///< support radius in voxels

    /// Density for a signed distance given in voxels (negative inside).
    double density(double distanceVoxels) const;
    std::string name() const;
};

/// "box" | "tent" | "gaussian"; throws std::invalid_argument naming the choices otherwise.
FilterKind filterKindFromString(const std::string& name);

}  // namespace volt
