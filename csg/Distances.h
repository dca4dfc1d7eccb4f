#pragma once
// Operations on signed distances, the things voxel CSG cannot do from densities: offsets, shells
// and smooth blends. A model of primitives, transforms and operations is turned back into one
// signed distance (distanceOf), and these act on it; the result is a primitive like any other.
//
//   ShapePtr d = distanceOf(*solid);            // min / max of the operands' distances
//   ShapePtr grown = offsetShape(d, 2.0);       // d - 2
//   ShapePtr fillet = blendShape(Solid::Kind::Union, a, b, 3.0);
//
// The blends are the circular ones: where two surfaces meet at a right angle and both distances
// are exact, the fillet (union), round (intersection) or groove (difference) is an arc of exactly
// the given radius, tangent to both. Their value may change up to sqrt(2) times faster than the
// true distance where the surfaces meet at a shallow angle (Shape::lipschitz says so).

#include "csg/Solid.h"
#include "voxelize/Shape.h"

#include <algorithm>
#include <vector>

namespace volt::csg {

/// The model's signed distance: union min, intersection max, difference max(a, -b, ...), under
/// its transforms (times the smallest scale, as the sampler takes them). Exact outside a union and
/// inside an intersection, a bound elsewhere, as for any CSG of distances. Throws
/// std::invalid_argument for a mesh, a volume or a color in it, which have no distance here.
ShapePtr distanceOf(const Solid& solid, const char* operation);

/// Grown by r (shrunk for r < 0): d - r. Exact where d is.
ShapePtr offsetShape(ShapePtr shape, double r);
/// The wall within `thickness` inside the surface: max(d, -d - thickness).
ShapePtr shellShape(ShapePtr shape, double thickness);
/// A smooth union, intersection or difference of a and b with a circular blend of `radius`.
ShapePtr blendShape(Solid::Kind kind, ShapePtr a, ShapePtr b, double radius);

/// The CSG of distances: the union of a and b, their intersection or a less b.
inline double combine(Solid::Kind kind, double a, double b) {
    return kind == Solid::Kind::Union          ? std::min(a, b)
           : kind == Solid::Kind::Intersection ? std::max(a, b)
                                               : std::max(a, -b);
}
/// The box of an operation's result from its operands' boxes: a union's holds them all, an
/// intersection's is their overlap, a difference's the first's.
openvdb::BBoxd combinedBounds(Solid::Kind kind, const std::vector<openvdb::BBoxd>& boxes);
/// The circular blends of two distances (combine() beyond `radius` from either surface).
double blend(Solid::Kind kind, double a, double b, double radius);

}  // namespace volt::csg
