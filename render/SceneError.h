#pragma once
// Errors in a scene file or in what it names: "scene.toml:12:5: message".

#include "util/Error.h"

#include <stdexcept>

namespace volt {

class SceneError : public Error {
public:
    using Error::Error;
};

}  // namespace volt
