// The .texture language: the bytes as a texture file, parsed and baked into a small sphere.
#include "fuzz/Fixtures.h"
#include "fuzz/FuzzTarget.h"
#include "lang/Source.h"
#include "texture/Bake.h"
#include "texture/TextureFunctions.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    volt::fuzz::writeFixtures();
    const auto path = volt::fuzz::writeInput("in.texture", data, size);
    volt::fuzz::expectCleanFailure(path.string(), volt::fuzz::text(data, size), [&] {
        const volt::SolidTexturePtr texture = volt::parseTexture(volt::lang::loadSource(path.string()));
        volt::bakeTexture(volt::fuzz::smallSphere(), *texture);
    });
    return 0;
}
