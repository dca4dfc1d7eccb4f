#include "util/ScalarType.h"

#include <stdexcept>
#include <utility>

namespace volt {
namespace {

struct TypeName {
    ScalarType type;
    const char* name;
    std::size_t size;
};
constexpr TypeName kTypes[] = {
    {ScalarType::UInt8, "uint8", 1},     {ScalarType::Int8, "int8", 1},
    {ScalarType::UInt16, "uint16", 2},   {ScalarType::Int16, "int16", 2},
    {ScalarType::UInt32, "uint32", 4},   {ScalarType::Int32, "int32", 4},
    {ScalarType::UInt64, "uint64", 8},   {ScalarType::Int64, "int64", 8},
    {ScalarType::Float32, "float32", 4}, {ScalarType::Float64, "float64", 8},
};

}  // namespace

const char* toString(ScalarType type) {
    for (const auto& t : kTypes)
        if (t.type == type) return t.name;
    return "?";
}

std::size_t sizeOf(ScalarType type) {
    for (const auto& t : kTypes)
        if (t.type == type) return t.size;
    return 0;
}

ScalarType scalarTypeFromString(const std::string& name) {
    static const std::pair<const char*, ScalarType> kAliases[] = {
        {"u8", ScalarType::UInt8},    {"i8", ScalarType::Int8},       {"u16", ScalarType::UInt16},
        {"i16", ScalarType::Int16},   {"u32", ScalarType::UInt32},    {"i32", ScalarType::Int32},
        {"u64", ScalarType::UInt64},  {"i64", ScalarType::Int64},     {"f32", ScalarType::Float32},
        {"f64", ScalarType::Float64}, {"float", ScalarType::Float32}, {"double", ScalarType::Float64},
    };
    for (const auto& t : kTypes)
        if (name == t.name) return t.type;
    for (const auto& [alias, type] : kAliases)
        if (name == alias) return type;
    throw std::invalid_argument(
        "unknown value type '" + name +
        "' (uint8, int8, uint16, int16, uint32, int32, uint64, int64, float32, float64)");
}

}  // namespace volt
