#pragma once
// A whole file read into memory for a text or small binary reader: refused, with a message in
// the reader's own error type, unless it is a regular file (not a FIFO, a device or a folder)
// and twice its size fits in the memory this process may use.
//
//   const std::string text = volt::readWholeFile("model.obj", volt::raiseMeshError);

#include "util/TextCursor.h"

#include <filesystem>
#include <string>

namespace volt {

std::string readWholeFile(const std::filesystem::path& path, TextCursor::Raise raise);

}  // namespace volt
