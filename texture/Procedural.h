#pragma once
// The procedural textures and their combinations. Lengths are in the object's units: `scale` is
// the size of a pattern's features (a marble vein's period, a ring's spacing, a noise blob).
// Every pattern maps a number in [0, 1] through its ColorRamp; checker and bands cycle through
// the ramp's colors instead. Seeds pick the noise, so the same arguments give the same texture.

#include "texture/SolidTexture.h"
#include "volume/Affine.h"

#include <cstdint>

namespace volt {

/// Cubes of edge `size`, colored by (floor(x/size) + floor(y/size) + floor(z/size)) mod n.
SolidTexturePtr checkerTexture(double size, ColorRamp colors);
/// Slabs of width `width` across `direction`: slab floor(p.d / width) mod n.
SolidTexturePtr bandsTexture(double width, const openvdb::Vec3d& direction, ColorRamp colors);
/// ramp(0.5 + 0.5 noise(p / scale))
SolidTexturePtr noiseTexture(double scale, std::uint64_t seed, ColorRamp ramp);
/// ramp(turbulence(p / scale, octaves))
SolidTexturePtr turbulenceTexture(double scale, int octaves, std::uint64_t seed, ColorRamp ramp);
/// Veins across `direction`: ramp(0.5 + 0.5 sin(2 pi (p.d / scale + turbulence * turb(p / scale)))).
SolidTexturePtr marbleTexture(double scale, const openvdb::Vec3d& direction, double turbulence, int octaves,
                              std::uint64_t seed, ColorRamp ramp);
/// Rings about the line through `center` along `axis`, one every `scale`:
/// ramp(0.5 - 0.5 cos(2 pi (r / scale + turbulence * noise(p / scale)))), r the distance to the axis.
SolidTexturePtr woodTexture(double scale, const openvdb::Vec3d& axis, const openvdb::Vec3d& center,
                            double turbulence, std::uint64_t seed, ColorRamp ramp);
/// Speckles: ramp(min(1, 1.5 turbulence(4 p / scale, 5))).
SolidTexturePtr graniteTexture(double scale, std::uint64_t seed, ColorRamp ramp);
/// A transfer function over the volume's value: ramp((value - low) / (high - low)).
SolidTexturePtr valueTexture(double low, double high, ColorRamp ramp);
SolidTexturePtr constantTexture(const openvdb::Vec3d& rgb);
/// (1 - m) a + m b, m the luminance of `by` clamped to [0, 1].
SolidTexturePtr mixTexture(SolidTexturePtr a, SolidTexturePtr b, SolidTexturePtr by);
/// The texture moved by `m`: the color at p is t's at m^-1 p.
SolidTexturePtr transformedTexture(const Affine& m, SolidTexturePtr t);

}  // namespace volt
