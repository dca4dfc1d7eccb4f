// volt serve SCENE.toml: the navigator, an interactive view of the scene in the browser
// (navigator/NavigatorServer.h), until interrupted.
#include "navigator/ServePlugin.h"
#include "tools/Command.h"
#include "util/Plugin.h"

#include <memory>
#include <stdexcept>

namespace volt::tools {

Command serveCommand() {
    return {"serve",
            "Open a scene in the browser: move through it, change it, save the view",
            {"SCENE.toml [--port P] [--host H]"},
            [](CLI::App& app) {
                struct Args {
                    std::string scene;
                    std::string host = "127.0.0.1";
                    int port = 0;
                };
                auto a = std::make_shared<Args>();
                app.add_option("scene", a->scene, "the scene file")->required();
                app.add_option("--port", a->port, "the port (default: the first free one from 8765)")
                    ->check(wholeNumberIn(1, 65535));
                app.add_option("--host", a->host,
                               "the address to listen on (default 127.0.0.1: this machine only; the token "
                               "guards any other)");
                return std::function<int()>([a] {
                    void* plugin = loadPlugin("libvolt_serve.so", "the navigator");
                    decltype(&volt_serve_plugin) serve;
                    pluginFunction(serve, plugin, "libvolt_serve.so", "volt_serve_plugin");
                    char error[4096];
                    if (serve(a->scene.c_str(), a->host.c_str(), a->port, error, sizeof error) != 0)
                        throw std::runtime_error(error);
                    return 0;
                });
            },
            {"volt serve samples/figure2/scene.toml             # then open the address it prints",
             "volt serve scene.toml --host 0.0.0.0 --port 8080  # from another machine, with the token"}};
}

}  // namespace volt::tools
