#include "fuzz/FuzzTarget.h"

#include "util/InputChecks.h"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <new>

namespace volt::fuzz {
namespace fs = std::filesystem;

const fs::path& scratch() {
    static const fs::path dir = [] {
        fs::path d = fs::temp_directory_path() / ("volt-fuzz-" + std::to_string(::getpid()));
        fs::create_directories(d);
        return d;
    }();
    return dir;
}

fs::path writeInput(const std::string& name, const void* data, std::size_t size) {
    const fs::path path = scratch() / name;
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(static_cast<const char*>(data), static_cast<std::streamsize>(size));
    return path;
}

fs::path writeInput(const std::string& name, std::string_view text) {
    return writeInput(name, text.data(), text.size());
}

namespace {

[[noreturn]] void broken(const std::string& why, const std::string& message) {
    std::fprintf(stderr, "volt-fuzz: %s: [%s]\n", why.c_str(), message.c_str());
    std::abort();
}

// Words that belong to C++ or a library, never to one of Volt's messages.
constexpr std::string_view kForeign[] = {"std::",     "bad_alloc", "basic_string", "vector::",
                                         "_M_",       "Error: ",   "what():",      "terminate called",
                                         "exception", "libpng",    "WARN"};

}  // namespace

void expectCleanFailure(const std::string& prefix, std::string_view input,
                        const std::function<void()>& work) {
    try {
        work();
    } catch (const std::bad_alloc&) {
        broken("an allocation failed instead of being refused", "std::bad_alloc");
    } catch (const std::exception& e) {
        // As `volt` prints it (volt::oneLine), less the file's own words that it quotes.
        const std::string message = oneLine(e.what());
        std::string own;
        for (std::size_t i = 0; i < message.size(); ++i) {
            if (message[i] == '\'')
                i = std::min(message.find('\'', i + 1), message.size());
            else
                own += message[i];
        }
        if (message.empty()) broken("an empty message", message);
        for (std::string_view word : kForeign)
            if (own.find(word) != std::string::npos && input.find(word) == std::string_view::npos)
                broken("a message in foreign words", message);
        if (message.rfind(prefix, 0) != 0)
            broken("a message that does not start with '" + prefix + "'", message);
    }
}

}  // namespace volt::fuzz
