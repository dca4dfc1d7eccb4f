// mode = "mip", "minip", "average" (a value along the ray, render/Projection.h: transfer) and
// "composite" (transfer-function samples composited front to back: transfer, shading, step).
// The transfer function (render/TransferFunction.h) is [[value, r, g, b, alpha], ...] or the
// path of a file of such lines; without one, a grey ramp over the volume's value range.
#include "render/Projection.h"
#include "render/Scene.h"
#include "render/SceneKinds.h"

namespace volt {
namespace fs = std::filesystem;

namespace {

class ProjectionMaker final : public ObjectMaker {
public:
    explicit ProjectionMaker(ProjectionSettings settings) : settings_(std::move(settings)) {}

    void addTo(Scene& scene, const ObjectDesc& desc) const override {
        const RenderVolume v = openVolume(desc, settings_.shaded);
        ProjectionSettings p = settings_;
        if (p.transfer.empty()) {  // grey over the declared range, or the values present
            float lo = 0.0f, hi = 1.0f;
            if (v.volume.valueRange)
                lo = float((*v.volume.valueRange)[0]), hi = float((*v.volume.valueRange)[1]);
            else if (v.volume.deferred)
                v.volume.deferred->evalMinMax(*v.volume.density, lo, hi);
            else
                v.volume.density->evalMinMax(lo, hi);
            p.transfer = TransferFunction::ramp(lo, hi, p.mode == ProjectionMode::Composite ? 0.05 : 1.0);
        }
        auto projection =
            std::make_unique<Projection>(v.field, v.worldFromIndex, std::move(p), v.volume.color);
        projection->name = desc.name;
        projection->effects = desc.effects;
        projection->clip.planes = desc.clip;
        scene.add(std::move(projection));
    }

private:
    ProjectionSettings settings_;
};

TransferFunction readTransfer(TomlReader& r, const toml::node& n, const fs::path& dir) {
    if (const auto* path = n.as_string()) {
        const fs::path file = dir / path->get();
        std::error_code ec;
        if (!fs::is_regular_file(file, ec))
            r.fail(n, "no such transfer function file '" + file.string() + "'");
        try {
            return TransferFunction::load(file);
        } catch (const std::exception& e) {
            r.fail(n, e.what());
        }
    }
    const toml::array* rows = n.as_array();
    if (!rows) r.fail(n, "transfer must be [[value, r, g, b, alpha], ...] or the path of a file");
    std::vector<TransferPoint> points;
    for (const toml::node& row : *rows) {
        const toml::array* a = row.as_array();
        double v[5];
        bool ok = a && a->size() == 5;
        for (std::size_t i = 0; ok && i < 5; ++i) {
            const auto x = (*a)[i].value<double>();
            ok = x.has_value();
            if (ok) v[i] = *x;
        }
        if (!ok) r.fail(row, "each transfer point is [value, r, g, b, alpha]");
        points.push_back({v[0], Vec3(v[1], v[2], v[3]), v[4]});
    }
    try {
        return TransferFunction(std::move(points));
    } catch (const std::exception& e) {
        r.fail(n, e.what());
    }
}

ProjectionSettings readSettings(const KindTable& t, ProjectionMode mode) {
    ProjectionSettings p;
    p.mode = mode;
    p.interpolation = t.common.interpolation;
    if (const toml::node* n = t.keys.node("transfer")) p.transfer = readTransfer(t.keys, *n, t.folder);
    return p;
}

}  // namespace

std::shared_ptr<const ObjectMaker> mipMode(const KindTable& t) {
    return std::make_shared<ProjectionMaker>(readSettings(t, ProjectionMode::Maximum));
}

std::shared_ptr<const ObjectMaker> minipMode(const KindTable& t) {
    return std::make_shared<ProjectionMaker>(readSettings(t, ProjectionMode::Minimum));
}

std::shared_ptr<const ObjectMaker> averageMode(const KindTable& t) {
    return std::make_shared<ProjectionMaker>(readSettings(t, ProjectionMode::Average));
}

std::shared_ptr<const ObjectMaker> compositeMode(const KindTable& t) {
    ProjectionSettings p = readSettings(t, ProjectionMode::Composite);
    p.shaded = t.keys.choice("shading", "none", {"none", "gradient"}) == "gradient";
    p.stepVoxels = t.keys.number("step", p.stepVoxels);
    if (!(p.stepVoxels > 0.0)) t.keys.failTable("step must be positive (voxels)");
    return std::make_shared<ProjectionMaker>(std::move(p));
}

}  // namespace volt
