#include "api/Scenes.h"

#include "api/Error.h"
#include "render/Scene.h"
#include "render/SceneDocument.h"
#include "render/SceneBuild.h"

namespace volt::api {

struct SceneFile::Impl {
    SceneDocument document;
    VolumeCache volumes;
};

SceneFile::SceneFile(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
SceneFile::SceneFile(SceneFile&&) noexcept = default;
SceneFile& SceneFile::operator=(SceneFile&&) noexcept = default;
SceneFile::~SceneFile() = default;

SceneFile SceneFile::open(const std::filesystem::path& file, const std::vector<std::string>& sets) {
    return guarded([&] { return SceneFile(std::unique_ptr<Impl>(new Impl{SceneDocument(file, sets), {}})); });
}

SceneFile SceneFile::fromText(const std::string& text, const std::filesystem::path& folder,
                              const std::vector<std::string>& sets, const std::string& name) {
    return guarded(
        [&] { return SceneFile(std::unique_ptr<Impl>(new Impl{SceneDocument(folder / name, text, sets), {}})); });
}

void SceneFile::set(const std::vector<std::string>& assignments) {
    guarded([&] { impl_->document.set(assignments, 0); });
}
int SceneFile::frames() const { return impl_->document.frames(); }
double SceneFile::framesPerSecond() const { return impl_->document.framesPerSecond(); }
bool SceneFile::animated() const { return impl_->document.animated(); }
SceneDesc SceneFile::frame(int f) {
    return guarded([&] {
        if (f < 0 || f >= frames())
            throw std::invalid_argument("frame " + std::to_string(f) + ": the scene has frames 0 to " +
                                        std::to_string(frames() - 1));
        return impl_->document.frame(f);
    });
}
void SceneFile::releaseVolumes() { impl_->volumes = VolumeCache(); }

Scene SceneFile::build(const SceneDesc& desc) { return guarded([&] { return buildScene(desc, &impl_->volumes); }); }
std::string SceneFile::text() { return guarded([&] { return impl_->document.text(); }); }

}  // namespace volt::api
