#include "util/Plugin.h"

#include <dlfcn.h>

#include <filesystem>
#include <stdexcept>
#include <string>

namespace volt {

namespace {

// Beside the executable (volt, the tests), or else beside the shared object this code is linked
// into (the Python module, which /usr/bin/python3 loads from elsewhere).
std::filesystem::path besideVolt(const char* file) {
    std::error_code ec;
    const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec).parent_path() / file;
    if (std::filesystem::exists(exe, ec)) return exe;
    Dl_info info{};
    if (dladdr(reinterpret_cast<void*>(&besideVolt), &info) && info.dli_fname && *info.dli_fname)
        return std::filesystem::absolute(info.dli_fname, ec).parent_path() / file;
    return exe;
}

}  // namespace

void* loadPlugin(const char* file, const char* what) {
    const std::filesystem::path lib = besideVolt(file);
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
