#include "lang/Value.h"

#include <stdexcept>

namespace volt::lang {

const Type* typeOf(const Value& v) {
    static constexpr const Type* kBuiltin[] = {&type::Number, &type::Vector, &type::String, &type::List};
    if (const Object* o = std::get_if<Object>(&v)) return o->type;
    return kBuiltin[v.index()];
}

openvdb::Vec3d scaleFactors(const Value& factor) {
    const openvdb::Vec3d f = typeOf(factor) == &type::Number ? openvdb::Vec3d(std::get<double>(factor))
                                                             : std::get<openvdb::Vec3d>(factor);
    if (f[0] == 0.0 || f[1] == 0.0 || f[2] == 0.0)
        throw std::invalid_argument("a scale factor must not be 0");
    return f;
}

}  // namespace volt::lang
