#pragma once
// The scalar types of scanned arrays and of images' samples, by the names the command line takes.
//
//   volt::ScalarType t = volt::scalarTypeFromString("uint16");   // sizeOf(t) == 2

#include <cstddef>
#include <string>

namespace volt {

enum class ScalarType { UInt8, Int8, UInt16, Int16, UInt32, Int32, UInt64, Int64, Float32, Float64 };

/// "uint8", "int16", "float32", ...
const char* toString(ScalarType type);
/// Accepts the names toString gives and the aliases u8/i16/f32/float/double/...; throws
/// std::invalid_argument naming the choices otherwise.
ScalarType scalarTypeFromString(const std::string& name);
std::size_t sizeOf(ScalarType type);

}  // namespace volt
