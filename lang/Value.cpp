#include "lang/Value.h"

#include <algorithm>
#include <stdexcept>

namespace volt::lang {

Value makeList(std::vector<Value> items) { return std::make_shared<const List>(List{std::move(items)}); }

Value makeList(const VectorList& vectors) {
    return makeList(std::vector<Value>(vectors.begin(), vectors.end()));
}

const Type* typeOf(const Value& v) {
    static constexpr const Type* kBuiltin[] = {&type::Number, &type::Vector, &type::String, &type::List};
    if (const Object* o = std::get_if<Object>(&v)) return o->type;
    return kBuiltin[v.index()];
}

bool accepts(const Type& want, const Value& v) {
    if (typeOf(v) == &want) return true;
    if (&want != &type::VectorList || typeOf(v) != &type::List) return false;
    const auto& items = std::get<ListPtr>(v)->items;
    return std::all_of(items.begin(), items.end(), [](const Value& i) { return typeOf(i) == &type::Vector; });
}

VectorList vectorList(const Value& v) {
    VectorList out;
    for (const Value& i : std::get<ListPtr>(v)->items) out.push_back(std::get<openvdb::Vec3d>(i));
    return out;
}

openvdb::Vec3d scaleFactors(const Value& factor) {
    const openvdb::Vec3d f = typeOf(factor) == &type::Number ? openvdb::Vec3d(std::get<double>(factor))
                                                             : std::get<openvdb::Vec3d>(factor);
    if (f[0] == 0.0 || f[1] == 0.0 || f[2] == 0.0)
        throw std::invalid_argument("a scale factor must not be 0");
    return f;
}

}  // namespace volt::lang
