#include "render/SceneKinds.h"

#include "render/Scene.h"
#include "util/MemoryBudget.h"
#include "volume/VolumeFile.h"

namespace volt {
namespace fs = std::filesystem;

// Each kind's read function, in its file under render/kinds/.
std::shared_ptr<const ObjectMaker> sphereShape(const KindTable&);
std::shared_ptr<const ObjectMaker> planeShape(const KindTable&);
std::shared_ptr<const ObjectMaker> polygonShape(const KindTable&);
std::shared_ptr<const ObjectMaker> boxShape(const KindTable&);
std::shared_ptr<const ObjectMaker> meshShape(const KindTable&);
std::shared_ptr<const ObjectMaker> isosurfaceMode(const KindTable&);
std::shared_ptr<const ObjectMaker> mipMode(const KindTable&);
std::shared_ptr<const ObjectMaker> minipMode(const KindTable&);
std::shared_ptr<const ObjectMaker> averageMode(const KindTable&);
std::shared_ptr<const ObjectMaker> compositeMode(const KindTable&);

const std::vector<ObjectKind>& shapeKinds() {
    static const std::vector<ObjectKind> kinds{
        {{"sphere", {"radius"}}, sphereShape},         // kinds/SphereShape.cpp
        {{"plane", {"point", "normal"}}, planeShape},  // kinds/PlaneShape.cpp
        {{"polygon", {"vertices"}}, polygonShape},     // kinds/PolygonShape.cpp
        {{"box", {"size"}}, boxShape},                 // kinds/BoxShape.cpp
        {{"mesh", {"mesh"}}, meshShape},               // kinds/MeshShape.cpp
    };
    return kinds;
}

const std::vector<ObjectKind>& volumeModes() {
    static const std::vector<ObjectKind> kinds{
        {{"isosurface", {"isovalue", "method"}}, isosurfaceMode},         // kinds/IsosurfaceMode.cpp
        {{"mip", {"transfer"}}, mipMode},                                 // kinds/ProjectionModes.cpp
        {{"minip", {"transfer"}}, minipMode},                             // kinds/ProjectionModes.cpp
        {{"average", {"transfer"}}, averageMode},                         // kinds/ProjectionModes.cpp
        {{"composite", {"transfer", "shading", "step"}}, compositeMode},  // kinds/ProjectionModes.cpp
    };
    return kinds;
}

fs::path existingFile(const KindTable& t, const char* key) {
    const fs::path p = t.folder / *t.keys.optionalString(key);
    std::error_code ec;
    if (!fs::is_regular_file(p, ec))
        t.keys.fail(*t.keys.node(key), std::string(key) + " file '" + p.string() + "' does not exist");
    return p;
}

namespace {

class ShapeMaker final : public ObjectMaker {
public:
    explicit ShapeMaker(std::function<std::unique_ptr<Object>(const Affine&)> make)
        : make_(std::move(make)) {}
    void addTo(Scene& scene, const ObjectDesc& desc) const override {
        std::unique_ptr<Object> object = make_(worldFromObject(desc.transform));
        object->name = desc.name;
        object->material = desc.material;
        object->effects = desc.effects;
        scene.add(std::move(object));
    }

private:
    std::function<std::unique_ptr<Object>(const Affine&)> make_;
};

}  // namespace

Affine worldFromObject(const TransformDesc& t) {
    return Affine::fromTRS(t.translate, t.rotateDegrees, t.scale);
}

std::shared_ptr<const ObjectMaker> shapeMaker(
    std::function<std::unique_ptr<Object>(const Affine& worldFromObject)> make) {
    return std::make_shared<ShapeMaker>(std::move(make));
}

RenderVolume openVolume(const ObjectDesc& desc, bool gradients) {
    // The render-side index of one volume may take at most what the process may use (80% of it).
    const auto maxFieldBytes = static_cast<std::size_t>(defaultMemoryLimit());
    RenderVolume v{
        readVolume(desc.volumePath, ReadMode::Deferred), nullptr, {}};  // leaves are read as rays reach them
    v.field = std::make_shared<BrickField>(v.volume.density, maxFieldBytes, BrickField::kCopyBytes,
                                           v.volume.deferred);
    if (gradients) v.field->buildGradients(maxFieldBytes);
    v.worldFromIndex = worldFromObject(desc.transform) * Affine::fromTransform(v.volume.transform());
    return v;
}

}  // namespace volt
