#pragma once
// Profiles: 2-D shapes in the xy plane - circles, rectangles, polygons, their unions,
// intersections, differences, transforms and offsets - each with a signed distance in the
// plane, and the solids made from them: extrude() along z and revolve() about the y axis.
//
//   ProfilePtr ring = combinedProfile(Solid::Kind::Difference, {circleProfile(10), circleProfile(8)});
//   ShapePtr tube = extrudeShape(ring, 30, 0, 1);                       // z from 0 to 30
//   ShapePtr flange = revolveShape(transformedProfile(rectangle, Affine::translation({20, 0, 0}), 1), 360);
//
// Distances: a circle's, a rectangle's and a polygon's are exact; their operations are the CSG of
// distances (exact outside a union, a bound elsewhere). A straight extrusion and a revolution keep
// the profile's distance exact; a twisted or tapered extrusion's changes faster than the true
// distance by a factor it reports (Shape::lipschitz), from the profile's reach and the twist and
// taper rates.

#include "csg/Solid.h"
#include "volume/Affine.h"
#include "voxelize/Shape.h"

#include <openvdb/Types.h>

#include <memory>
#include <vector>

namespace volt::csg {

class Profile {
public:
    virtual ~Profile() = default;
    /// Signed distance in the plane, negative inside.
    virtual double distance(const openvdb::Vec2d& p) const = 0;
    /// A box (its z ignored) that holds the profile.
    virtual openvdb::BBoxd bounds() const = 0;
    /// How many profiles one distance() evaluates, as Shape::evaluations().
    virtual double evaluations() const { return 1.0; }
};
using ProfilePtr = std::shared_ptr<const Profile>;

/// Each throws std::invalid_argument for a size that is not positive or a degenerate polygon.
ProfilePtr circleProfile(double radius);
ProfilePtr rectangleProfile(double width, double height);  ///< centered at the origin
ProfilePtr polygonProfile(const std::vector<openvdb::Vec2d>& vertices);

ProfilePtr combinedProfile(Solid::Kind kind, std::vector<ProfilePtr> operands);
/// Under a transform of the plane (its linear part in xy, its offset's z 0); distances times
/// `minScale`, the transform's smallest scale.
ProfilePtr transformedProfile(ProfilePtr profile, const Affine& toParent, double minScale);
ProfilePtr offsetProfile(ProfilePtr profile, double r);

/// The profile swept along z from 0 to `height`, turned by `twistDegrees` (right-handed about z)
/// and scaled by `scale` at the top, both growing linearly with z.
ShapePtr extrudeShape(ProfilePtr profile, double height, double twistDegrees, double scale);
/// The profile (x the radius, y the height; it must lie at x >= 0) swept about the y axis by
/// `degrees`, as rotate([0, a, 0]) for a from 0 to `degrees`; 360 or more is the whole turn.
ShapePtr revolveShape(ProfilePtr profile, double degrees);

}  // namespace volt::csg
