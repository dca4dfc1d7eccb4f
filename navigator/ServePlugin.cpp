#include "navigator/ServePlugin.h"

#include "navigator/NavigatorServer.h"

#include <csignal>
#include <cstdio>
#include <cstring>
#include <exception>
#include <new>

namespace {

volt::NavigatorServer* running = nullptr;
extern "C" void stopServing(int) {
    if (running) running->stop();
}

int failWith(const char* message, char* error, std::size_t errorSize) {
    if (errorSize > 0) {
        std::strncpy(error, message, errorSize - 1);
        error[errorSize - 1] = '\0';
    }
    return 1;
}

}  // namespace

int volt_serve_plugin(const char* scene, const char* host, int port, char* error, std::size_t errorSize) {
    try {
        volt::ViewSession session(scene);
        volt::NavigatorServer server(session, volt::ServeOptions{host, port, {}});
        running = &server;
        std::signal(SIGINT, stopServing);
        std::signal(SIGTERM, stopServing);
        std::printf("volt serve: open %s\n", server.address().c_str());
        std::fflush(stdout);
        server.listen();
        running = nullptr;
        return 0;
    } catch (const std::bad_alloc&) {
        running = nullptr;
        return failWith("out of memory: the job needs more than this machine could give it", error, errorSize);
    } catch (const std::exception& e) {
        running = nullptr;
        return failWith(e.what(), error, errorSize);
    }
}
