#pragma once
// Volt's own plugins: libraries that only some inputs need (OpenImageIO for pictures, tinygltf
// and Draco for glTF), loaded on first use, so that every other command starts without them
// (each such library costs a process milliseconds of relocations at start-up).
//
//   void* lib = volt::loadPlugin("libvolt_gltf.so", "the glTF reader");
//   auto entry = reinterpret_cast<Entry>(volt::pluginFunction(lib, "libvolt_gltf.so", "volt_gltf_plugin"));

namespace volt {

/// The plugin `file` from the folder of the running executable, where the build puts both
/// (build/bin). Throws std::runtime_error "cannot load WHAT: <the loader's message>".
void* loadPlugin(const char* file, const char* what);

/// The function `name` of a loaded plugin; throws std::runtime_error "FILE: not Volt's plugin
/// (it lacks NAME)" where the library found is another one.
void* pluginFunction(void* plugin, const char* file, const char* name);

/// The same, into a function pointer of the declaration's type (decltype(&volt_oiio_read)).
template <typename F>
void pluginFunction(F& out, void* plugin, const char* file, const char* name) {
    out = reinterpret_cast<F>(pluginFunction(plugin, file, name));
}

}  // namespace volt
