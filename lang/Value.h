#pragma once
// The values of Volt's languages (.csg models, textures): numbers, vectors, strings, lists of
// values, and objects of the types a library adds to the language (csg/ adds shapes, texture/
// adds textures). The language core knows an object only by its type.
//
//   inline constexpr lang::ObjectType<Solid> kShape{{"a shape"}};
//   lang::Value v = kShape.wrap(solid);   // into the language
//   SolidPtr s = kShape.unwrap(v);        // out of it; typeOf(v) == &kShape

#include <openvdb/Types.h>

#include <memory>
#include <string>
#include <variant>
#include <vector>

namespace volt::lang {

/// A type, as messages name it ("a number"). There is one object per type; types compare by address.
struct Type {
    const char* name;
};

/// The language's own types.
namespace type {
inline constexpr Type Number{"a number"};
inline constexpr Type Vector{"a vector [x, y, z]"};
inline constexpr Type String{"a string"};
inline constexpr Type List{"a list"};
/// A parameter's type only: a list whose items are all vectors.
inline constexpr Type VectorList{"a list of vectors [[x, y, z], ...]"};
}  // namespace type

using VectorList = std::vector<openvdb::Vec3d>;

struct List;
using ListPtr = std::shared_ptr<const List>;

/// A value of a library's type: shared and immutable.
struct Object {
    const Type* type;
    std::shared_ptr<const void> value;
};

using Value = std::variant<double, openvdb::Vec3d, std::string, ListPtr, Object>;

/// A list's items, shared and immutable like objects.
struct List {
    std::vector<Value> items;
};

Value makeList(std::vector<Value> items);
Value makeList(const VectorList& vectors);

/// The value's type; a list is type::List whatever it holds.
const Type* typeOf(const Value& v);
/// Whether `v` may be passed where `want` is asked: of that type, or a list of vectors for type::VectorList.
bool accepts(const Type& want, const Value& v);
/// A list of vectors as vectors; the value must be one (accepts(type::VectorList, v)).
VectorList vectorList(const Value& v);

/// A library's type of objects of class T, and the conversions to and from Value.
template <typename T>
struct ObjectType : Type {
    Value wrap(std::shared_ptr<const T> p) const { return Object{this, std::move(p)}; }
    /// The object a value holds; the value must be of this type (the evaluator checks arguments).
    std::shared_ptr<const T> unwrap(const Value& v) const {
        return std::static_pointer_cast<const T>(std::get<Object>(v).value);
    }
};

/// scale()'s factor, a number or a vector, as a vector; throws std::invalid_argument for a 0.
openvdb::Vec3d scaleFactors(const Value& factor);

}  // namespace volt::lang
