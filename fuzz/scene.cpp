// Scene files: the bytes as a scene .toml, read, built (its volumes, meshes and transfer
// functions loaded from the scratch folder's fixtures) and rendered at no more than 24x24 - an
// animation's first, middle and last frames, sharing their volumes.
#include "fuzz/Fixtures.h"
#include "fuzz/FuzzTarget.h"
#include "render/SceneBuild.h"
#include "render/Renderer.h"
#include "render/Scene.h"
#include "render/SceneDocument.h"
#include "render/SceneKinds.h"

#include <algorithm>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    volt::fuzz::writeFixtures();
    const auto path = volt::fuzz::writeInput("in.toml", data, size);
    volt::fuzz::expectCleanFailure(path.string(), volt::fuzz::text(data, size), [&] {
        volt::SceneDocument doc(path);
        volt::VolumeCache volumes;
        for (int f : {0, doc.frames() / 2, doc.frames() - 1}) {
            volt::SceneDesc desc = doc.frame(f);
            desc.image.width = std::min(desc.image.width, 24);
            desc.image.height = std::min(desc.image.height, 24);
            desc.image.samples = std::min(desc.image.samples, 4);
            volt::render(volt::buildScene(desc, &volumes));
        }
    });
    return 0;
}
