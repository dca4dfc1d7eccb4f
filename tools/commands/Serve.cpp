// volt serve SCENE.toml: the navigator, an interactive view of the scene in the browser
// (navigator/NavigatorServer.h), until interrupted.
#include "navigator/NavigatorServer.h"
#include "tools/Command.h"

#include <csignal>
#include <cstdio>
#include <memory>

namespace volt::tools {
namespace {

NavigatorServer* running = nullptr;
extern "C" void stopServing(int) {
    if (running) running->stop();
}

}  // namespace

Command serveCommand() {
    return {"serve",
            "Open a scene in the browser: move through it, change it, save the view",
            {"SCENE.toml [--port P] [--host H]"},
            [](CLI::App& app) {
                struct Args {
                    std::string scene;
                    ServeOptions options;
                };
                auto a = std::make_shared<Args>();
                app.add_option("scene", a->scene, "the scene file")->required();
                app.add_option("--port", a->options.port, "the port (default: the first free one from 8765)")
                    ->check(wholeNumberIn(1, 65535));
                app.add_option("--host", a->options.host,
                               "the address to listen on (default 127.0.0.1: this machine only; the token "
                               "guards any other)");
                return std::function<int()>([a] {
                    ViewSession session(a->scene);
                    NavigatorServer server(session, a->options);
                    running = &server;
                    std::signal(SIGINT, stopServing);
                    std::signal(SIGTERM, stopServing);
                    std::printf("volt serve: open %s\n", server.address().c_str());
                    std::fflush(stdout);
                    server.listen();
                    running = nullptr;
                    return 0;
                });
            }};
}

}  // namespace volt::tools
