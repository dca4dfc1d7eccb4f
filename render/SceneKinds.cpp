#include "render/SceneKinds.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "render/Scene.h"
#include "volume/VolumeInfo.h"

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
    SeenVolumeMaker(TransferChoice transfer, FieldNeeds needs, double defaultAlpha, SeenVolumeFactory make)
        : transfer_(std::move(transfer)),
          needs_(needs),
          defaultAlpha_(defaultAlpha),
          make_(std::move(make)) {}

    void addTo(const BuildContext& build, const ObjectDesc& desc) const override {
        const RenderVolume v = openVolume(build, desc, needs_);
        TransferFunction transfer = transfer_.points;
        if (transfer.empty()) {  // the map over its range, or the declared range, or the values present
            double lo = 0.0, hi = 1.0;
            if (transfer_.range && !transfer_.rangeInPercent) {
                lo = (*transfer_.range)[0], hi = (*transfer_.range)[1];
            } else {
                float l = 0.0f, h = 1.0f;
                if (transfer_.rangeInPercent || !v.volume.valueRange) {  // the values present
                    if (v.volume.deferred)
                        v.volume.deferred->evalMinMax(*v.volume.density, l, h);
                    else
                        v.volume.density->evalMinMax(l, h);
                } else {
                    l = float((*v.volume.valueRange)[0]), h = float((*v.volume.valueRange)[1]);
                }
                lo = l, hi = h > l ? h : l + 1.0;
                if (transfer_.rangeInPercent) {  // read every leaf: the values' spread, as volt info gives it
                    const ValueHistogram spread = valueHistogram(v.volume, lo, hi);
                    lo = spread.percentile((*transfer_.range)[0]), hi = spread.percentile((*transfer_.range)[1]);
                    if (!(hi > lo)) hi = lo + (h - l) / ValueHistogram::kBins;
                }
            }
            const std::array<double, 2> alpha = transfer_.opacity.value_or(std::array<double, 2>{0.0, defaultAlpha_});
            transfer = TransferFunction::colorMap(transfer_.map, lo, hi, alpha[0], alpha[1]);
        }
        std::unique_ptr<SeenVolume> volume = make_(v, std::move(transfer));
        volume->name = desc.name;
        volume->effects = desc.effects;
        volume->clip.planes = desc.clip;
        build.scene.add(std::move(volume));
    }

private:
    TransferChoice transfer_;
    FieldNeeds needs_;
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

TransferChoice readTransfer(const KindTable& t) {
    TransferChoice choice;
    const toml::node* n = t.keys.node("transfer");
    if (!n) return choice;
    if (!n->is_table()) {
        choice.points = readTransferAt(t.keys, *n, t.folder);
        return choice;
    }
    // { map = "viridis", range = [lo, hi], opacity = [a0, a1] }
    TomlReader r(*n->as_table(), t.keys.file(), "transfer's");
    choice.map = r.string("map", "");
    const std::vector<std::string> maps = TransferFunction::colorMaps();
    if (choice.map.empty() || std::find(maps.begin(), maps.end(), choice.map) == maps.end()) {
        std::string names;
        for (const std::string& m : maps) names += (names.empty() ? "" : ", ") + m;
        if (choice.map.empty()) r.failTable("table names a color map: map = \"viridis\" (" + names + ")");
        r.fail(*r.node("map"), "map '" + choice.map + "' is not a color map (" + names + ")");
    }
    auto pair = [&](const char* key, bool unit) -> std::optional<std::array<double, 2>> {
        const toml::node* node = r.node(key);
        if (!node) return std::nullopt;
        const toml::array* a = node->as_array();
        std::optional<double> v0, v1;
        // A range may be percentiles: ["1%", "99%"].
        auto percent = [&](const toml::node& e) -> std::optional<double> {
            const auto* text = e.as_string();
            if (!text || text->get().empty() || text->get().back() != '%') return std::nullopt;
            char* end = nullptr;
            const std::string number = text->get().substr(0, text->get().size() - 1);
            const double p = std::strtod(number.c_str(), &end);
            if (end != number.c_str() + number.size() || !(p >= 0.0 && p <= 100.0))
                r.fail(e, "a percentile is \"P%\" with P from 0 to 100");
            return p;
        };
        if (!unit && a && a->size() == 2 && (*a)[0].is_string() && (*a)[1].is_string()) {
            v0 = percent((*a)[0]), v1 = percent((*a)[1]);
            if (v0 && v1) choice.rangeInPercent = true;
        } else if (a && a->size() == 2) {
            v0 = (*a)[0].value<double>(), v1 = (*a)[1].value<double>();
        }
        if (!v0 || !v1 || !std::isfinite(*v0) || !std::isfinite(*v1))
            r.fail(*node, std::string(key) + (unit ? " is two finite numbers [from, to]"
                                                   : " is two finite numbers [from, to] or percentiles [\"1%\", \"99%\"]"));
        const double v[2] = {*v0, *v1};
        if (unit && !(v[0] >= 0.0 && v[0] <= 1.0 && v[1] >= 0.0 && v[1] <= 1.0))
            r.fail(*node, "opacity is two numbers in [0, 1]");
        if (!unit && !(v[1] > v[0])) r.fail(*node, "range must rise: [low, high]");
        return std::array<double, 2>{v[0], v[1]};
    };
    choice.range = pair("range", false);
    choice.opacity = pair("opacity", true);
    r.finish();
    return choice;
}

std::shared_ptr<const ObjectMaker> seenVolumeMaker(TransferChoice transfer, FieldNeeds needs,
                                                   double defaultAlpha, SeenVolumeFactory make) {
    return std::make_shared<SeenVolumeMaker>(std::move(transfer), needs, defaultAlpha, std::move(make));
}

}  // namespace volt
