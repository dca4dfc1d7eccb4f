#include "render/SceneKinds.h"

#include "render/Scene.h"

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
        {{"mip", {"transfer"}}, mipMode},                                 // kinds/ExtremeModes.cpp
        {{"minip", {"transfer"}}, minipMode},                             // kinds/ExtremeModes.cpp
        {{"average", {"transfer"}}, averageMode},                         // kinds/AverageMode.cpp
        {{"composite", {"transfer", "shading", "step"}}, compositeMode},  // kinds/CompositeMode.cpp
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
    void addTo(const BuildContext& build, const ObjectDesc& desc) const override {
        std::unique_ptr<Object> object = make_(worldFromObject(desc.transform));
        object->name = desc.name;
        object->material = desc.material;
        object->effects = desc.effects;
        build.scene.add(std::move(object));
    }

private:
    std::function<std::unique_ptr<Object>(const Affine&)> make_;
};

class SeenVolumeMaker final : public ObjectMaker {
public:
    SeenVolumeMaker(TransferFunction transfer, bool gradients, double defaultAlpha, SeenVolumeFactory make)
        : transfer_(std::move(transfer)),
          gradients_(gradients),
          defaultAlpha_(defaultAlpha),
          make_(std::move(make)) {}

    void addTo(const BuildContext& build, const ObjectDesc& desc) const override {
        const RenderVolume v = openVolume(build, desc, gradients_);
        TransferFunction transfer = transfer_;
        if (transfer.empty()) {  // grey over the declared range, or the values present
            float lo = 0.0f, hi = 1.0f;
            if (v.volume.valueRange)
                lo = float((*v.volume.valueRange)[0]), hi = float((*v.volume.valueRange)[1]);
            else if (v.volume.deferred)
                v.volume.deferred->evalMinMax(*v.volume.density, lo, hi);
            else
                v.volume.density->evalMinMax(lo, hi);
            transfer = TransferFunction::ramp(lo, hi, defaultAlpha_);
        }
        std::unique_ptr<SeenVolume> volume = make_(v, std::move(transfer));
        volume->name = desc.name;
        volume->effects = desc.effects;
        volume->clip.planes = desc.clip;
        build.scene.add(std::move(volume));
    }

private:
    TransferFunction transfer_;
    bool gradients_;
    double defaultAlpha_;
    SeenVolumeFactory make_;
};

TransferFunction readTransferAt(TomlReader& r, const toml::node& n, const fs::path& dir) {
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

}  // namespace

Affine worldFromObject(const TransformDesc& t) {
    return Affine::fromTRS(t.translate, t.rotateDegrees, t.scale);
}

std::shared_ptr<const ObjectMaker> shapeMaker(
    std::function<std::unique_ptr<Object>(const Affine& worldFromObject)> make) {
    return std::make_shared<ShapeMaker>(std::move(make));
}

TransferFunction readTransfer(const KindTable& t) {
    const toml::node* n = t.keys.node("transfer");
    return n ? readTransferAt(t.keys, *n, t.folder) : TransferFunction();
}

std::shared_ptr<const ObjectMaker> seenVolumeMaker(TransferFunction transfer, bool gradients,
                                                   double defaultAlpha, SeenVolumeFactory make) {
    return std::make_shared<SeenVolumeMaker>(std::move(transfer), gradients, defaultAlpha, std::move(make));
}

}  // namespace volt
