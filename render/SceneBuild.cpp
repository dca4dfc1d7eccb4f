#include "render/SceneBuild.h"

#include "render/SceneError.h"
#include "render/SceneKinds.h"
#include "util/MemoryBudget.h"
#include "volume/VolumeFile.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <new>
#include <string>
#include <vector>

namespace volt {
namespace fs = std::filesystem;

namespace {

// `fit = true`: the camera looks at the center of what it frames, from its direction, near
// enough that the bounding sphere of those objects, less the margin, fills the view. It frames
// the visible objects with finite bounds whose `fit` is not false; a polygon only where its `fit`
// is true, or where nothing else would be framed: a floor under a model made the model a speck.
// framed[i] says which of the scene's objects (then its projections) may be framed.
CameraDesc fitted(Scene& scene, CameraDesc cam, const SceneDesc& desc, const std::vector<char>& framed,
                  const std::vector<std::string>& leftOut) {
    openvdb::BBoxd box;
    auto add = [&box](const openvdb::BBoxd& b) {
        for (int a = 0; a < 3; ++a)
            if (!std::isfinite(b.min()[a]) || !std::isfinite(b.max()[a])) return;
        box.expand(b);
    };
    const std::size_t objects = scene.objects.size();
    for (int pass = 0; pass < 2 && !(box.min()[0] <= box.max()[0]); ++pass) {
        for (std::size_t i = 0; i < objects; ++i)
            if (scene.objects[i]->effects.visible && (pass == 1 || framed[i])) add(scene.bounds[i]);
        for (std::size_t i = 0; i < scene.projections.size(); ++i)
            if (scene.projections[i]->effects.visible && (pass == 1 || framed[objects + i]))
                add(scene.projectionBounds[i]);
        if (pass == 0 && !leftOut.empty() && box.min()[0] <= box.max()[0]) {
            std::string names;
            for (const std::string& n : leftOut) names += (names.empty() ? "" : ", ") + n;
            scene.notes.push_back(desc.file.filename().string() + ": [camera] fit leaves out the polygon" +
                                  (leftOut.size() > 1 ? "s " : " ") + names + " (fit = true on it frames it)");
        }
    }
    if (!(box.min()[0] <= box.max()[0]))
        throw SceneError(desc.file.string() + ": [camera] fit: nothing visible has finite bounds to frame");
    const Vec3 center = box.getCenter(), back = (cam.eye - cam.lookAt).unit();
    const double radius = std::max(0.5 * box.extents().length(), 1e-9) / (1.0 - cam.margin);
    const double aspect = double(desc.image.width) / desc.image.height;
    char line[320];
    if (cam.type == CameraDesc::Type::Perspective) {
        const double v = cam.fovDegrees * M_PI / 180.0, h = 2.0 * std::atan(std::tan(v / 2.0) * aspect);
        cam.eye = center + back * (radius / std::sin(std::min(v, h) / 2.0));
        std::snprintf(line, sizeof line, "camera (fit): eye = [%.6g, %.6g, %.6g], look_at = [%.6g, %.6g, %.6g], fov = %.6g",
                      cam.eye[0], cam.eye[1], cam.eye[2], center[0], center[1], center[2], cam.fovDegrees);
    } else {
        cam.height = 2.0 * radius * std::max(1.0, 1.0 / aspect);
        cam.eye = center + back * (2.0 * radius);
        std::snprintf(line, sizeof line,
                      "camera (fit): eye = [%.6g, %.6g, %.6g], look_at = [%.6g, %.6g, %.6g], height = %.6g", cam.eye[0],
                      cam.eye[1], cam.eye[2], center[0], center[1], center[2], cam.height);
    }
    scene.details.push_back(line);
    cam.lookAt = center;
    return cam;
}

}  // namespace

Scene buildScene(const SceneDesc& desc, VolumeCache* cache) {
    Scene scene{desc.image, desc.render, Camera(desc.camera, desc.image.width, desc.image.height), desc.lights,
                {},         {},          {},
                {},         {},          {}};
    const BuildContext build{scene, cache};
    std::vector<char> objectFramed, projectionFramed;  // for each object and projection made
    std::vector<std::string> leftOut;                  // polygons that fit passes over
    for (std::size_t i = 0; i < desc.objects.size(); ++i) {
        const ObjectDesc& o = desc.objects[i];
        try {
            o.maker->addTo(build, o);
        } catch (const std::bad_alloc&) {
            throw SceneError(o.where + "out of memory building the object (the process may use " +
                             formatGiB(defaultMemoryLimit() / 0.8) + ")");
        } catch (const std::exception& e) {
            throw SceneError(o.where + e.what());
        }
        const bool framed = o.fit.value_or(o.kind != "polygon");
        if (!o.fit && !framed) leftOut.push_back(o.name.empty() ? "object " + std::to_string(i + 1) : "'" + o.name + "'");
        objectFramed.resize(scene.objects.size(), framed);
        projectionFramed.resize(scene.projections.size(), framed);
    }
    if (desc.camera.fit) {
        std::vector<char> framed = objectFramed;
        framed.insert(framed.end(), projectionFramed.begin(), projectionFramed.end());
        scene.camera = Camera(fitted(scene, desc.camera, desc, framed, leftOut), desc.image.width, desc.image.height);
    }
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

RenderVolume openVolume(const BuildContext& build, const ObjectDesc& desc, FieldNeeds needs) {
    std::optional<RenderVolume> cached;
    if (build.volumes) cached = build.volumes->find(desc.volumePath, needs.gradients);
    RenderVolume v;
    if (cached) {
        v = *cached;
    } else {
        // The render-side index of one volume may take at most what the process may use (80% of it).
        const auto maxFieldBytes = static_cast<std::size_t>(defaultMemoryLimit());
        v.volume = readVolume(desc.volumePath, ReadMode::Deferred);  // leaves are read as rays reach them
        v.field =
            std::make_shared<BrickField>(v.volume.density, maxFieldBytes, needs.copyBytes, v.volume.deferred);
        if (needs.gradients) v.field->buildGradients(maxFieldBytes);
        if (build.volumes) build.volumes->add(desc.volumePath, needs.gradients, v);
    }
    v.worldFromIndex = worldFromObject(desc.transform) * Affine::fromTransform(v.volume.transform());
    return v;
}

}  // namespace volt
