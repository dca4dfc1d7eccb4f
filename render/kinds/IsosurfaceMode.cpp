// mode = "isosurface": isovalue (by default 0.5 for a density, 0 for a level set) and, with
// trilinear interpolation, the root finder's method (bisection or analytic).
#include "render/Isosurface.h"
#include "render/Scene.h"
#include "render/SceneKinds.h"

#include <optional>

namespace volt {
namespace {

class IsosurfaceMaker final : public ObjectMaker {
public:
    IsosurfaceMaker(std::optional<double> isovalue, IsoMethod method)
        : isovalue_(isovalue), method_(method) {}

    void addTo(const BuildContext& build, const ObjectDesc& desc) const override {
        const RenderVolume v = openVolume(build, desc, FieldNeeds{});
        const bool levelSet = v.volume.kind == VolumeKind::LevelSet;
        IsosurfaceSettings iso;
        iso.interpolation = desc.interpolation;
        iso.method = method_;
        iso.insideAbove = !levelSet;
        iso.isovalue = isovalue_.value_or(ownIsovalue(v.volume.kind).value_or(0.5));  // a scan: 0.5
        auto object = std::make_unique<Isosurface>(v.field, v.worldFromIndex, iso, v.volume.color);
        object->name = desc.name;
        object->material = desc.material;
        object->effects = desc.effects;
        object->clip.planes = desc.clip;
        build.scene.add(std::move(object));
    }

private:
    std::optional<double> isovalue_;
    IsoMethod method_;
};

}  // namespace

std::shared_ptr<const ObjectMaker> isosurfaceMode(const KindTable& t) {
    const std::optional<double> isovalue = t.keys.optionalNumber("isovalue");
    const bool hasMethod = t.keys.has("method");
    const std::string method = t.keys.choice("method", "bisection", {"bisection", "analytic"});
    const bool nearest = t.common.interpolation == Interpolation::Nearest;
    if (nearest && hasMethod)
        t.keys.fail(
            *t.keys.node("method"),
            "'method' is for trilinear interpolation; nearest takes the first voxel beyond the isovalue");
    return std::make_shared<IsosurfaceMaker>(
        isovalue, method == "analytic" ? IsoMethod::Analytic : IsoMethod::Bisection);
}

}  // namespace volt
