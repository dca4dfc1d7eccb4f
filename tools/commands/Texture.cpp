// volt texture IN.vdb TEXTURE -o OUT.vdb: a solid texture baked into a color grid (texture/Bake.h).
#include "lang/Source.h"
#include "texture/Bake.h"
#include "texture/TextureFunctions.h"
#include "tools/Command.h"
#include "util/AtomicFile.h"
#include "volume/VolumeFile.h"

#include <memory>

namespace volt::tools {

Command textureCommand() {
    return {"texture",
            "Bake a solid texture into a volume's color grid",
            {"IN.vdb TEXTURE -o OUT.vdb"},
            [](CLI::App& app) {
                struct Args {
                    std::string input, texture, output;
                };
                auto a = std::make_shared<Args>();
                app.add_option("volume", a->input, "the .vdb file to color")->required();
                app.add_option("texture", a->texture,
                               "an expression such as 'marble(scale = 4)' or a .texture file")
                    ->required();
                app.add_option("-o,--output", a->output, "the .vdb file to write")->required()->check(kFileName);
                return std::function<int()>([a] {
                    checkDestination(a->output);
                    const lang::Source src = looksLikeFile(a->texture, ".texture")
                                                 ? lang::loadSource(a->texture)
                                                 : lang::inlineSource(a->texture);
                    const SolidTexturePtr texture = parseTexture(src);
                    writeVolume(bakeTexture(readVolume(a->input), *texture), a->output);
                    return 0;
                });
            }};
}

}  // namespace volt::tools
