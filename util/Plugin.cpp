#include "util/Plugin.h"

#include <dlfcn.h>

#include <filesystem>
#include <stdexcept>
#include <string>

namespace volt {

void* loadPlugin(const char* file, const char* what) {
    std::error_code ec;
    const std::filesystem::path lib =
        std::filesystem::read_symlink("/proc/self/exe", ec).parent_path() / file;
    void* handle = dlopen(lib.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) throw std::runtime_error(std::string("cannot load ") + what + ": " + dlerror());
    return handle;
}

void* pluginFunction(void* plugin, const char* file, const char* name) {
    void* f = dlsym(plugin, name);
    if (!f) throw std::runtime_error(std::string(file) + ": not Volt's plugin (it lacks " + name + ")");
    return f;
}

}  // namespace volt
