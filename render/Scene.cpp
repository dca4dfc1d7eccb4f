#include "render/Scene.h"

#include "render/Affine.h"
#include "render/Geometry.h"
#include "render/Isosurface.h"
#include "render/MeshObject.h"
#include "voxelize/MeshReader.h"
#include "render/SceneError.h"
#include "volume/MemoryBudget.h"
#include "volume/VolumeFile.h"

#include <stdexcept>

namespace volt {
namespace {

// The render-side index of one volume may take at most what the process may use (80% of it).
std::size_t maxFieldBytes() { return static_cast<std::size_t>(defaultMemoryLimit()); }

// An isosurface (an Object) or a projection, whichever the object's mode asks for.
void addVolumeObject(const ObjectDesc& desc, Scene& scene) {
    try {
        const Volume volume = readVolume(desc.volumePath, ReadMode::Deferred);  // leaves are read as rays reach them
        auto field = std::make_shared<BrickField>(volume.density, maxFieldBytes(), BrickField::kCopyBytes, volume.deferred);
        if (desc.mode == "composite" && desc.shaded) field->buildGradients(maxFieldBytes());
        const Affine worldFromIndex =
            Affine::fromTRS(desc.transform.translate, desc.transform.rotateDegrees, desc.transform.scale) *
            Affine::fromTransform(volume.transform());
        if (desc.mode == "isosurface") {
            IsosurfaceSettings iso;
            iso.method = desc.method;
            iso.insideAbove = volume.kind != VolumeKind::LevelSet;
            iso.isovalue = desc.isovalue.value_or(volume.kind == VolumeKind::LevelSet ? 0.0 : 0.5);
            auto object = std::make_unique<Isosurface>(field, worldFromIndex, iso, volume.color);
            object->name = desc.name;
            object->material = desc.material;
            object->effects = desc.effects;
            object->clip.planes = desc.clip;
            scene.add(std::move(object));
            return;
        }
        ProjectionSettings p;
        p.mode = desc.mode == "mip"       ? ProjectionMode::Maximum
                 : desc.mode == "minip"   ? ProjectionMode::Minimum
                 : desc.mode == "average" ? ProjectionMode::Average
                                          : ProjectionMode::Composite;
        p.nearest = desc.method == IsoMethod::Nearest;
        p.shaded = desc.shaded;
        p.stepVoxels = desc.stepVoxels;
        p.transfer = desc.transfer;
        if (p.transfer.empty()) {  // grey over the declared range, or the values present
            float lo = 0.0f, hi = 1.0f;
            if (volume.valueRange) lo = float((*volume.valueRange)[0]), hi = float((*volume.valueRange)[1]);
            else if (volume.deferred) volume.deferred->evalMinMax(*volume.density, lo, hi);
            else volume.density->evalMinMax(lo, hi);
            p.transfer = TransferFunction::ramp(lo, hi, p.mode == ProjectionMode::Composite ? 0.05 : 1.0);
        }
        auto projection = std::make_unique<Projection>(field, worldFromIndex, std::move(p), volume.color);
        projection->name = desc.name;
        projection->effects = desc.effects;
        projection->clip.planes = desc.clip;
        scene.add(std::move(projection));
    } catch (const std::exception& e) {
        throw SceneError(desc.where + e.what());
    }
}

std::unique_ptr<Object> buildShapeObject(const ObjectDesc& desc) {
    try {
        const Affine worldFromObject =
            Affine::fromTRS(desc.transform.translate, desc.transform.rotateDegrees, desc.transform.scale);
        const ShapeDesc& s = desc.shape;
        switch (s.kind) {
        case ShapeDesc::Kind::Sphere: return std::make_unique<SphereObject>(worldFromObject, s.radius);
        case ShapeDesc::Kind::Plane: return std::make_unique<PlaneObject>(worldFromObject, s.point, s.normal);
        case ShapeDesc::Kind::Polygon: return std::make_unique<PolygonObject>(worldFromObject, s.vertices);
        case ShapeDesc::Kind::Box: return std::make_unique<BoxObject>(worldFromObject, s.size);
        case ShapeDesc::Kind::Mesh: {
            TriangleMesh mesh = readMesh(s.meshPath);
            mesh.validate(s.meshPath.string());
            return std::make_unique<MeshObject>(worldFromObject, std::move(mesh));
        }
        case ShapeDesc::Kind::None: break;
        }
        throw std::logic_error("no shape");
    } catch (const std::exception& e) {
        throw SceneError(desc.where + e.what());
    }
}

}  // namespace

Scene buildScene(const SceneDesc& desc) {
    Scene scene{desc.image, desc.render, Camera(desc.camera, desc.image.width, desc.image.height), desc.lights, {}, {}, {}, {}};
    for (const ObjectDesc& o : desc.objects) {
        if (o.shape.kind == ShapeDesc::Kind::None) {
            addVolumeObject(o, scene);
            continue;
        }
        std::unique_ptr<Object> object = buildShapeObject(o);
        object->name = o.name;
        object->material = o.material;
        object->effects = o.effects;
        scene.add(std::move(object));
    }
    return scene;
}

}  // namespace volt
