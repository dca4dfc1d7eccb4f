// volt texture IN.vdb TEXTURE -o OUT.vdb: a solid texture baked into a color grid (api/Models.h).
#include "api/Models.h"
#include "api/Volumes.h"
#include "tools/Command.h"

#include <memory>

namespace volt::tools {

Command textureCommand() {
    return {
        "texture",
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
                api::checkOutput(a->output);
                api::writeVolume(api::bakeTexture(api::readVolume(a->input), a->texture), a->output);
                return 0;
            });
        },
        {"volt texture nut.vdb 'marble(scale = 4)' -o marble-nut.vdb",
         "volt texture head.vdb skin.texture -o painted.vdb"}};
}

}  // namespace volt::tools
