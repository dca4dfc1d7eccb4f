#include "navigator/ViewSession.h"

#include "render/SceneBuild.h"
#include "render/SceneError.h"
#include "util/AtomicFile.h"
#include "volume/VolumeFile.h"

#include <nlohmann/json.hpp>

#include <fstream>
#include <sstream>

namespace volt {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr const char* kSavedMarker = "# Written by volt serve";
constexpr int kBins = 64;

json vec(const Vec3& v) { return json::array({v[0], v[1], v[2]}); }

// The volume's values in kBins bins over its value range: what the transfer function editor
// draws under its control points.
json histogram(const fs::path& file) {
    const Volume v = readVolume(file);
    float low = 0.0f, high = 0.0f;
    v.density->evalMinMax(low, high);
    const double lo = v.valueRange ? (*v.valueRange)[0] : low, hi = v.valueRange ? (*v.valueRange)[1] : high;
    std::vector<double> counts(kBins, 0.0);
    if (hi > lo)
        for (auto it = v.density->cbeginValueOn(); it; ++it) {
            const int bin = std::clamp(int((double(*it) - lo) / (hi - lo) * kBins), 0, kBins - 1);
            counts[std::size_t(bin)] += double(it.getVoxelCount());
        }
    return json{{"lo", lo}, {"hi", hi}, {"counts", counts}};
}

}  // namespace

ViewSession::ViewSession(const fs::path& scene)
    : file_(scene), document_(std::make_unique<SceneDocument>(scene)), desc_(document_->frame(0)) {}

void ViewSession::set(const std::vector<std::string>& assignments) {
    // The edited scene must build - its volumes open, and are volumes - before it is kept: an
    // edit naming a file that is not a volume would fail every request after it.
    desc_ = document_->set(assignments, 0, [this](const SceneDesc& d) { buildScene(d, &cache_); });
}

Scene ViewSession::build(const SceneDesc& desc) { return buildScene(desc, &cache_); }

std::vector<SceneDesc> ViewSession::frames() {
    std::vector<SceneDesc> all;
    for (int f = 0; f < document_->frames(); ++f) all.push_back(document_->frame(f));
    document_->frame(0);  // the document at the view's frame again
    return all;
}

std::string ViewSession::outline() {
    json objects = json::array();
    for (std::size_t i = 0; i < desc_.objects.size(); ++i) {
        const ObjectDesc& o = desc_.objects[i];
        json entry{{"kind", o.kind},
                   {"name", o.name},
                   {"volume", !o.volumePath.empty()},
                   {"material",
                    {{"color", vec(o.material.color)},
                     {"diffuse", o.material.diffuse},
                     {"specular", o.material.specular},
                     {"shininess", o.material.shininess},
                     {"reflection", o.material.reflection},
                     {"transmission", o.material.transmission}}},
                   {"visible", o.effects.visible},
                   {"cast_shadows", o.effects.castShadows}};
        if (!o.volumePath.empty()) {
            std::string& h = histograms_[o.volumePath];
            if (h.empty()) h = histogram(o.volumePath).dump();
            entry["histogram"] = json::parse(h);
        }
        objects.push_back(std::move(entry));
    }
    json lights = json::array();
    for (const Light& l : desc_.lights)
        lights.push_back(
            {{"position", vec(l.position)}, {"intensity", l.intensity}, {"color", vec(l.color)}});
    std::ostringstream table;
    table << toml::json_formatter(document_->table());
    return json{
        {"file", file_.filename().string()},
        {"animated", document_->animated()},
        {"frames", document_->frames()},
        {"image",
         {{"width", desc_.image.width}, {"height", desc_.image.height}, {"samples", desc_.image.samples}}},
        {"render", {{"max_depth", desc_.render.maxDepth}}},
        {"camera",
         {{"eye", vec(desc_.camera.eye)},
          {"look_at", vec(desc_.camera.lookAt)},
          {"up", vec(desc_.camera.up)},
          {"fov", desc_.camera.fovDegrees},
          {"orthographic", desc_.camera.type == CameraDesc::Type::Orthographic},
          {"height", desc_.camera.height}}},
        {"objects", objects},
        {"lights", lights},
        {"document", json::parse(table.str())}}
        .dump();
}

fs::path ViewSession::outputBeside(const std::string& extension) const {
    return file_.parent_path() / (file_.stem().string() + "-view" + extension);
}

fs::path ViewSession::save() {
    const fs::path target = outputBeside(".toml");
    std::error_code ec;
    if (fs::exists(target, ec)) {
        std::ifstream in(target);
        std::string first;
        std::getline(in, first);
        if (first.rfind(kSavedMarker, 0) != 0)
            throw SceneError(target.string() + ": exists and was not written by volt serve; not replaced");
    }
    checkDestination(target);
    const fs::path tmp = temporaryBeside(target);
    {
        std::ofstream out(tmp, std::ios::binary);
        out << kSavedMarker << " from " << file_.filename().string()
            << " (the view and the edits made in it)\n"
            << document_->text() << "\n";
        if (!out) {
            discardTemporary(tmp);
            throw SceneError(target.string() + ": cannot be written");
        }
    }
    commitTemporary(tmp, target);
    return target;
}

}  // namespace volt
