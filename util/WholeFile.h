#pragma once
// A whole file read into memory for a text or small binary reader: refused, with a message in
// the reader's own error type, unless it is a regular file (not a FIFO, a device or a folder)
// and twice its size fits in the memory this process may use. /proc's files, whose size reads
// 0, are read as empty.
//
//   const std::string text = volt::readWholeFile("model.obj", volt::raiseMeshError);

#include "util/TextCursor.h"

#include <filesystem>
#include <string>

namespace volt {

/// Why `path` cannot be read as a file, in a few words ("no such file", "is a directory", "is
/// not a regular file (a FIFO, device or socket)"), or empty when it can: checked before a
/// reader opens it, since opening a FIFO blocks and a device never ends.
std::string notAFile(const std::filesystem::path& path);

std::string readWholeFile(const std::filesystem::path& path, TextCursor::Raise raise);

}  // namespace volt
