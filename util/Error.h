#pragma once
// Volt's one error type: what every error of Volt's derives from (a volume's, a mesh's, a scene's,
// a model's), and the one type that crosses the public API (api/). Its what() is Volt's one-line
// message, naming the file and, where there is one, the line and column.
//
//   try { ... } catch (const volt::Error& e) { std::fprintf(stderr, "volt: %s\n", e.what()); }

#include <stdexcept>

namespace volt {

class Error : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

}  // namespace volt
