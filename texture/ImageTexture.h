#pragma once
// A 2D picture projected onto an object (read through OpenImageIO: PNG, JPEG, TIFF, EXR, ...).
// The picture repeats; pixels are bilinearly filtered and 8- and 16-bit ones decoded from sRGB.
//
//   planar       along `axis`: u = (p - origin).e1 / width, v = (p - origin).e2 / height
//   cylindrical  about the line through `origin` along `axis`: u = angle / 2 pi,
//                v = (p - origin).axis / height
//   spherical    about `origin`, `axis` the pole: u = angle / 2 pi, v = latitude / pi + 1/2
//
// e1 is x made perpendicular to the axis (y when the axis is x), e2 = axis x e1; u runs left to
// right, v bottom to top. For axis z that is the picture lying in the xy plane, x to the right.

#include "texture/SolidTexture.h"

#include <filesystem>
#include <string>

namespace volt {

enum class Projection2D { Planar, Cylindrical, Spherical };
/// Throws std::invalid_argument naming the choices.
Projection2D projection2DFromString(const std::string& name);

struct ImageProjection {
    Projection2D kind = Projection2D::Planar;
    openvdb::Vec3d axis{0, 0, 1}, origin{0, 0, 0};
    double width = 1.0, height = 1.0;
};

/// Throws std::runtime_error "path: reason" for a file that is not a readable image.
SolidTexturePtr imageTexture(const std::filesystem::path& path, const ImageProjection& projection);

}  // namespace volt
