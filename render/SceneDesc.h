#pragma once
// The description of a scene, as the scene file gives it (docs/scene-format.md). Objects are made
// from it afterwards (render/Scene.h), each by what its kind read (render/SceneKinds.h); nothing
// here touches a volume file.

#include "render/ClipPlanes.h"
#include "render/Interpolation.h"
#include "render/Light.h"
#include "render/Object.h"


#include <filesystem>
#include <memory>
#include <string>
#include <optional>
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
    bool fit = false;          ///< aim at what is visible and back off until it fills the view
    double margin = 0.05;      ///< with fit: the share of the framed size left free on each side
};

struct RenderDesc {
    int maxDepth = 5;  ///< reflection and refraction bounces after the camera ray
    Vec3 background{0.0, 0.0, 0.0};
    Vec3 ambient{0.1, 0.1, 0.1};  ///< I_a
};

struct TransformDesc {
    Vec3 translate{0.0, 0.0, 0.0};
    Vec3 rotateDegrees{0.0, 0.0, 0.0};
    Vec3 scale{1.0, 1.0, 1.0};
};

class ObjectMaker;  // render/SceneKinds.h

/// An [[object]]: the keys every object has, and what its kind read from its own keys.
struct ObjectDesc {
    std::string kind;  ///< its shape ("sphere", ...) or its volume's mode ("isosurface", "mip", ...)
    std::shared_ptr<const ObjectMaker> maker;  ///< makes the object when the scene is built
    std::string name;
    std::filesystem::path volumePath;  ///< volumes: resolved against the scene file's folder
    Interpolation interpolation = Interpolation::Trilinear;  ///< volumes
    std::vector<ClipPlane> clip;                             ///< volumes: cut planes (render/ClipPlanes.h)
    TransformDesc transform;
    Material material;
    Effects effects;
    /// Whether [camera] fit frames it; none: yes, except a polygon (a floor, a wall, a mirror).
    std::optional<bool> fit;
    std::string where;  ///< "scene.toml:12:1: " for errors found when making the object
};

struct SceneDesc {
    std::filesystem::path file;
    ImageDesc image;
    CameraDesc camera;
    RenderDesc render;
    std::vector<Light> lights;
    std::vector<ObjectDesc> objects;
};


}  // namespace volt
