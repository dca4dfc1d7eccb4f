#pragma once
// A walk over a .vdb file's bytes, the way OpenVDB's reader will take them, before OpenVDB sees
// them. OpenVDB trusts what a file says: a length read from a corrupt file is allocated or read
// into a fixed buffer as it stands (a heap overflow for a raw block longer than its node), a
// count is reserved before anything is read. This check follows the format (file versions 222
// to 224: OpenVDB 3 and later) and refuses, before anything is allocated, every string, count,
// compressed block and node that does not fit in the bytes present or in memory; transforms that
// are not finite or are singular; tile flags that are not 0 or 1; node origins that are not
// aligned or repeat; and grid types other than trees of numbers and vectors in the standard
// 5-4-3 configuration.
//
//   volt::checkVdbBytes(data, size, "in.vdb");   // throws VolumeError "in.vdb: ..."

#include <cstddef>
#include <filesystem>

namespace volt {

void checkVdbBytes(const unsigned char* data, std::size_t size, const std::filesystem::path& path);

}  // namespace volt
