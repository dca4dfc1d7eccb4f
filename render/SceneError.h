#pragma once
// Errors in a scene file or in what it names: "scene.toml:12:5: message".

#include <stdexcept>

namespace volt {

class SceneError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

}  // namespace volt
