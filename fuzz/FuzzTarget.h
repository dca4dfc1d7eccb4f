#pragma once
// What every fuzz target shares (fuzz/README.md). A target is one file defining
// LLVMFuzzerTestOneInput: it writes the input where a reader expects a file, calls the reader,
// and lets a Volt error pass only if its message keeps Volt's promise (the file named first, no
// C++ or library words outside the file's own quoted words); anything else - a crash, a sanitizer report, a
// hang, a runaway allocation, a broken message - is a finding.
//
//   extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
//       const auto path = volt::fuzz::writeInput("in.ply", data, size);
//       volt::fuzz::expectCleanFailure(path.string(), {(const char*)data, size}, [&] { volt::readMesh(path);
//       }); return 0;
//   }

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <string_view>

namespace volt::fuzz {

/// This process's scratch folder (made on first use, under /tmp).
const std::filesystem::path& scratch();
/// The input as text.
inline std::string_view text(const std::uint8_t* data, std::size_t size) {
    return {reinterpret_cast<const char*>(data), size};
}
/// Writes `size` bytes to scratch()/name and returns the path.
std::filesystem::path writeInput(const std::string& name, const void* data, std::size_t size);
std::filesystem::path writeInput(const std::string& name, std::string_view text);

/// Runs `work` on `input`; a std::exception must carry a clean message that starts with `prefix`
/// (the file's path), or the process aborts with the message shown. Words the input holds itself
/// (a path it names, say) may stand in the message.
void expectCleanFailure(const std::string& prefix, std::string_view input, const std::function<void()>& work);

}  // namespace volt::fuzz
