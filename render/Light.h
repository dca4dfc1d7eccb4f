#pragma once
// A light of the scene: a point light, attenuated with distance, or a directional one (the sun).
// The scene file's [[light]] tables (render/kinds/LightKinds.cpp) make them; the tracer and the
// composited volumes shade with them.

#include <openvdb/Types.h>

namespace volt {

struct Light {
    enum class Type { Point, Directional } type = Type::Point;
    openvdb::Vec3d position{0.0, 100.0, 0.0};
    openvdb::Vec3d direction{0.0, -1.0, 0.0};  ///< the direction the light travels, unit length
    openvdb::Vec3d color{1.0, 1.0, 1.0};
    double intensity = 1.0;
    openvdb::Vec3d attenuation{1.0, 0.0, 0.0};  ///< constant, linear, quadratic
};

}  // namespace volt
