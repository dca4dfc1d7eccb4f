#include "render/Scene.h"

#include "render/SceneError.h"
#include "render/SceneKinds.h"

namespace volt {

Scene buildScene(const SceneDesc& desc) {
    Scene scene{desc.image,  desc.render, Camera(desc.camera, desc.image.width, desc.image.height),
                desc.lights, {},          {},
                {},          {}};
    for (const ObjectDesc& o : desc.objects) {
        try {
            o.maker->addTo(scene, o);
        } catch (const std::exception& e) {
            throw SceneError(o.where + e.what());
        }
    }
    return scene;
}

}  // namespace volt
