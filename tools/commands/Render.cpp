// volt render SCENE.toml -o IMAGE: a scene file ray traced (render/Renderer.h).
#include "render/Renderer.h"
#include "tools/Command.h"
#include "util/AtomicFile.h"

#include <memory>

namespace volt::tools {

Command renderCommand() {
    return {"render", "Ray trace a scene file to an image", {"SCENE.toml -o IMAGE.png"}, [](CLI::App& app) {
                struct Args {
                    std::string scene, output;
                };
                auto a = std::make_shared<Args>();
                app.add_option("scene", a->scene, "a scene .toml file")->required();
                app.add_option("-o,--output", a->output, "the image to write (.png, .exr, .tif, .jpg)")
                    ->required();
                return std::function<int()>([a] {
                    checkDestination(a->output);
                    const Scene scene = buildScene(loadSceneDesc(a->scene));
                    const Image image = render(scene);
                    writeImage(image, a->output);
                    endWithoutTeardown();
                    return 0;
                });
            }};
}

}  // namespace volt::tools
