#pragma once
// The native volume: what every part of Volt reads and writes.
//
//   volt::Volume v;
//   v.density = openvdb::FloatGrid::create(0.0f);      // occupancy in [0, 1] or a scalar value
//   v.color   = openvdb::Vec3SGrid::create();           // optional linear RGB
//   v.kind    = volt::VolumeKind::Sampled;
//   v.setTransform(openvdb::math::Transform::createLinearTransform(0.5));
//   v.validate();                                       // throws VolumeError if inconsistent
//
// Both grids share one transform (voxel size, anisotropic allowed, and origin in world units).
// The density grid carries the volt:* metadata (the README's Formats section) when written;
// `extra` holds any further string metadata a producer wants to keep.

#include <openvdb/openvdb.h>

#include <map>
#include <memory>
#include <optional>
#include "util/Error.h"

#include <stdexcept>
#include <string>

namespace volt {

/// Every error about a volume or a volume file; the message names the file where there is one.
class VolumeError : public Error {
public:
    using Error::Error;
};
/// A volume reader's TextCursor::Raise.
[[noreturn]] inline void raiseVolumeError(const std::string& message) { throw VolumeError(message); }

enum class VolumeKind {
    Sampled,   ///< a modeled object: density = volume-sampled occupancy, surface at 0.5
    Scalar,    ///< scanned data: density = the value as measured
    LevelSet,  ///< a signed distance field from another tool (OpenVDB level set), surface at 0
};

/// The isovalue of a kind's own surface: 0.5 for a sampled solid, 0 for a level set, none for a
/// scan (whose surface is where its user says).
inline std::optional<double> ownIsovalue(VolumeKind kind) {
    if (kind == VolumeKind::Sampled) return 0.5;
    if (kind == VolumeKind::LevelSet) return 0.0;
    return std::nullopt;
}

class DeferredLeaves;

/// The smallest voxel size a grid can have: OpenVDB takes a linear map whose determinant is below
/// 3e-15 for singular ("Non-zero scale values required"), which is a voxel of 1.44e-5 a side.
inline constexpr double kSmallestVoxelSize = 1.5e-5;
/// Throws std::invalid_argument, in Volt's words, unless h is finite and at least kSmallestVoxelSize.
void requireVoxelSize(double h);

const char* toString(VolumeKind kind);
VolumeKind volumeKindFromString(const std::string& text);  // throws VolumeError

struct Volume {
    openvdb::FloatGrid::Ptr density;  ///< required; named "density" in files
    openvdb::Vec3SGrid::Ptr color;    ///< optional; named "color" in files
    /// Set when the density's leaves were left in the file (readVolume's ReadMode::Deferred):
    /// their values come from here, not from the grid's leaves.
    std::shared_ptr<const DeferredLeaves> deferred;

    VolumeKind kind = VolumeKind::Sampled;
    std::string filter;                        ///< for Sampled: the filter's name ("gaussian", ...)
    double filterRadius = 0.0;                 ///< for Sampled: the filter's radius in voxels
    std::optional<openvdb::Vec2d> valueRange;  ///< the range the values are meant to span
    std::map<std::string, std::string> extra;  ///< further metadata, kept as "volt:<key>"

    /// Gives both grids this transform.
    void setTransform(openvdb::math::Transform::Ptr xform);
    const openvdb::math::Transform& transform() const { return density->transform(); }

    /// Throws VolumeError unless density exists and color (if any) shares its transform.
    void validate() const;
};

}  // namespace volt
