#include "render/SceneBuild.h"

#include "render/SceneError.h"
#include "render/SceneKinds.h"
#include "util/MemoryBudget.h"
#include "volume/VolumeFile.h"

#include <algorithm>
#include <cmath>

namespace volt {
namespace fs = std::filesystem;

namespace {

// `fit = true`: the camera looks at the center of what is visible, from its direction, near
// enough that the bounding sphere of the visible objects with finite bounds fills the view.
CameraDesc fitted(const Scene& scene, CameraDesc cam, const SceneDesc& desc) {
    openvdb::BBoxd box;
    auto add = [&box](const openvdb::BBoxd& b) {
        for (int a = 0; a < 3; ++a)
            if (!std::isfinite(b.min()[a]) || !std::isfinite(b.max()[a])) return;
        box.expand(b);
    };
    for (std::size_t i = 0; i < scene.objects.size(); ++i)
        if (scene.objects[i]->effects.visible) add(scene.bounds[i]);
    for (std::size_t i = 0; i < scene.projections.size(); ++i)
        if (scene.projections[i]->effects.visible) add(scene.projectionBounds[i]);
    if (!(box.min()[0] <= box.max()[0]))
        throw SceneError(desc.file.string() + ": [camera] fit: nothing visible has finite bounds to frame");
    const Vec3 center = box.getCenter(), back = (cam.eye - cam.lookAt).unit();
    const double radius = std::max(0.5 * box.extents().length(), 1e-9);
    const double aspect = double(desc.image.width) / desc.image.height;
    if (cam.type == CameraDesc::Type::Perspective) {
        const double v = cam.fovDegrees * M_PI / 180.0, h = 2.0 * std::atan(std::tan(v / 2.0) * aspect);
        cam.eye = center + back * (radius / std::sin(std::min(v, h) / 2.0));
    } else {
        cam.height = 2.0 * radius * std::max(1.0, 1.0 / aspect);
        cam.eye = center + back * (2.0 * radius);
    }
    cam.lookAt = center;
    return cam;
}

}  // namespace

Scene buildScene(const SceneDesc& desc, VolumeCache* cache) {
    Scene scene{desc.image, desc.render, Camera(desc.camera, desc.image.width, desc.image.height), desc.lights,
                {},         {},          {},
                {}};
    const BuildContext build{scene, cache};
    for (const ObjectDesc& o : desc.objects) {
        try {
            o.maker->addTo(build, o);
        } catch (const std::exception& e) {
            throw SceneError(o.where + e.what());
        }
    }
    if (desc.camera.fit)
        scene.camera = Camera(fitted(scene, desc.camera, desc), desc.image.width, desc.image.height);
    return scene;
}

std::optional<RenderVolume> VolumeCache::find(const fs::path& file, bool gradients) const {
    const auto it = volumes_.find({file, gradients});
    if (it == volumes_.end()) return std::nullopt;
    return it->second;
}

void VolumeCache::add(const fs::path& file, bool gradients, const RenderVolume& volume) {
    volumes_.emplace(std::make_pair(file, gradients), volume);
}

RenderVolume openVolume(const BuildContext& build, const ObjectDesc& desc, bool gradients) {
    std::optional<RenderVolume> cached;
    if (build.volumes) cached = build.volumes->find(desc.volumePath, gradients);
    RenderVolume v;
    if (cached) {
        v = *cached;
    } else {
        // The render-side index of one volume may take at most what the process may use (80% of it).
        const auto maxFieldBytes = static_cast<std::size_t>(defaultMemoryLimit());
        v.volume = readVolume(desc.volumePath, ReadMode::Deferred);  // leaves are read as rays reach them
        v.field = std::make_shared<BrickField>(v.volume.density, maxFieldBytes, BrickField::kCopyBytes,
                                               v.volume.deferred);
        if (gradients) v.field->buildGradients(maxFieldBytes);
        if (build.volumes) build.volumes->add(desc.volumePath, gradients, v);
    }
    v.worldFromIndex = worldFromObject(desc.transform) * Affine::fromTransform(v.volume.transform());
    return v;
}

}  // namespace volt
