#pragma once
// What a mesh reader says of a file it cannot read ("read" when it reads it), for tests that a
// reader's error is one line naming the file.

#include "mesh/MeshReader.h"

#include <filesystem>
#include <string>

namespace volt::test {

inline std::string readError(const std::filesystem::path& path) {
    try {
        readMesh(path);
    } catch (const MeshError& e) {
        return e.what();
    }
    return "read";
}

}  // namespace volt::test
