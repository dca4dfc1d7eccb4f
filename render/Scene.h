#pragma once
// A scene ready to render, created from its description: the camera, the lights and the objects
// with their render-side data (volumes copied into DenseFields).
//
//   volt::Scene scene = volt::buildScene(volt::loadSceneDesc("scene.toml"));
//   volt::Hit hit;
//   if (scene.intersect(ray, hit)) ...

#include "render/Camera.h"
#include "render/Object.h"
#include "render/SceneDesc.h"

#include <memory>
#include <vector>

namespace volt {

struct Scene {
    ImageDesc image;
    RenderDesc render;
    Camera camera;
    std::vector<LightDesc> lights;
    std::vector<std::unique_ptr<Object>> objects;

    /// Closest hit with ray.tMin < t < ray.tMax among the objects for which `accept` is true.
    template <typename Accept>
    bool intersect(const Ray& ray, Hit& hit, Accept accept) const;
    bool intersect(const Ray& ray, Hit& hit) const {
        return intersect(ray, hit, [](const Object& o) { return o.effects.visible; });
    }
};

/// Loads every volume the description names. Throws SceneError naming the scene file and the
/// object's line when a volume cannot be read or does not fit.
Scene buildScene(const SceneDesc& desc);

template <typename Accept>
bool Scene::intersect(const Ray& ray, Hit& hit, Accept accept) const {
    bool found = false;
    for (const auto& object : objects) {
        if (!accept(*object)) continue;
        found |= object->intersect(ray, hit);
    }
    return found;
}

}  // namespace volt
