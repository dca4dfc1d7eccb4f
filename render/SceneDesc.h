#pragma once
// The plain description of a scene, as the scene file gives it (docs/scene-format.md). Objects
// are created from it afterwards (render/Scene.h); nothing here touches a volume file.

#include "render/Isosurface.h"
#include "render/ClipPlanes.h"
#include "render/TransferFunction.h"
#include "render/Object.h"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace volt {

struct ImageDesc {
    int width = 500;
    int height = 500;
    int samples = 1;  ///< per pixel, stratified
    /// When > 0, adaptive antialiasing as POV-Ray's +A: one ray a pixel, and all `samples` only
    /// in pixels whose color differs from a neighbour's by more than this (|dR| + |dG| + |dB|).
    double adaptive = 0.0;
};

struct CameraDesc {
    enum class Type { Perspective, Orthographic } type = Type::Perspective;
    Vec3 eye{0.0, 0.0, -100.0};
    Vec3 lookAt{0.0, 0.0, 0.0};
    Vec3 up{0.0, 1.0, 0.0};
    double fovDegrees = 40.0;  ///< vertical, perspective
    double height = 100.0;     ///< world units the image spans vertically, orthographic
};

struct RenderDesc {
    int maxDepth = 5;  ///< reflection and refraction bounces after the camera ray
    Vec3 background{0.0, 0.0, 0.0};
    Vec3 ambient{0.1, 0.1, 0.1};  ///< I_a
};

struct LightDesc {
    enum class Type { Point, Directional } type = Type::Point;
    Vec3 position{0.0, 100.0, 0.0};
    Vec3 direction{0.0, -1.0, 0.0};  ///< the direction the light travels
    Vec3 color{1.0, 1.0, 1.0};
    double intensity = 1.0;
    Vec3 attenuation{1.0, 0.0, 0.0};  ///< constant, linear, quadratic
};

struct TransformDesc {
    Vec3 translate{0.0, 0.0, 0.0};
    Vec3 rotateDegrees{0.0, 0.0, 0.0};
    Vec3 scale{1.0, 1.0, 1.0};
};

/// A geometric object's shape and parameters (unused for volumes).
struct ShapeDesc {
    enum class Kind { None, Sphere, Plane, Polygon, Box, Mesh } kind = Kind::None;
    double radius = 1.0;                 ///< sphere
    Vec3 point{0.0}, normal{0.0, 1.0, 0.0};  ///< plane
    std::vector<Vec3> vertices;          ///< polygon
    Vec3 size{1.0, 1.0, 1.0};            ///< box: full side lengths
    std::filesystem::path meshPath;      ///< mesh, resolved against the scene file's folder
};

struct ObjectDesc {
    std::string name;
    ShapeDesc shape;
    std::filesystem::path volumePath;  ///< resolved against the scene file's folder
    std::string mode = "isosurface";  ///< or "mip", "minip", "average", "composite"
    std::optional<double> isovalue;    ///< default: 0.5 for densities, 0 for level sets
    IsoMethod method = IsoMethod::Bisection;  ///< interpolation and root finding
    TransferFunction transfer;        ///< projections; empty: a grey ramp over the value range
    bool shaded = false;              ///< composite: gradient shading with the lights
    double stepVoxels = 0.5;          ///< composite: sampling step
    std::vector<ClipPlane> clip;      ///< volumes: cut planes (render/ClipPlanes.h)
    TransformDesc transform;
    Material material;
    Effects effects;
    std::string where;  ///< "scene.toml:12:1: " for errors found when loading the object
};

struct SceneDesc {
    std::filesystem::path file;
    ImageDesc image;
    CameraDesc camera;
    RenderDesc render;
    std::vector<LightDesc> lights;
    std::vector<ObjectDesc> objects;
};

/// Parses a scene file. Throws SceneError "file:line:col: message" for a syntax error, an
/// unknown key, a value of the wrong type or out of range, or a volume file that does not exist.
SceneDesc loadSceneDesc(const std::filesystem::path& file);

}  // namespace volt
