#include "render/Scene.h"

#include "render/Affine.h"
#include "render/Isosurface.h"
#include "render/SceneError.h"
#include "volume/VolumeFile.h"

#include <stdexcept>

namespace volt {
namespace {

// The dense render-side copy of one volume may take at most this much memory.
constexpr std::size_t kMaxDenseBytes = std::size_t(8) << 30;

std::unique_ptr<Object> buildVolumeObject(const ObjectDesc& desc) {
    try {
        const Volume volume = readVolume(desc.volumePath);
        auto field = std::make_shared<const DenseField>(*volume.density, kMaxDenseBytes);
        const Affine worldFromObject =
            Affine::fromTRS(desc.transform.translate, desc.transform.rotateDegrees, desc.transform.scale);
        IsosurfaceSettings iso;
        iso.insideAbove = volume.kind != VolumeKind::LevelSet;
        iso.isovalue = desc.isovalue.value_or(volume.kind == VolumeKind::LevelSet ? 0.0 : 0.5);
        auto object = std::make_unique<Isosurface>(field, worldFromObject * Affine::fromTransform(volume.transform()), iso);
        return object;
    } catch (const std::exception& e) {
        throw SceneError(desc.where + e.what());
    }
}

}  // namespace

Scene buildScene(const SceneDesc& desc) {
    Scene scene{desc.image, desc.render, Camera(desc.camera, desc.image.width, desc.image.height), desc.lights, {}};
    for (const ObjectDesc& o : desc.objects) {
        std::unique_ptr<Object> object = buildVolumeObject(o);
        object->name = o.name;
        object->material = o.material;
        object->effects = o.effects;
        scene.objects.push_back(std::move(object));
    }
    return scene;
}

}  // namespace volt
