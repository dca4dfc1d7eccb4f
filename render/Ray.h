#pragma once
// Rays and the record of a ray-object hit.

#include <openvdb/Types.h>

#include <limits>

namespace volt {

using Vec3 = openvdb::Vec3d;

struct Ray {
    Vec3 origin;
    Vec3 dir;  ///< unit length in world space
    double tMin = 0.0;
    double tMax = std::numeric_limits<double>::infinity();
    /// Any hit will do (a shadow ray): objects may report a crossing without refining it.
    bool anyHit = false;
    /// tMin cuts a longer ray, which began at tWhole, to the part that this process renders
    /// (render/Bricks.h): a march samples as the whole ray's does (render/Isosurface.h).
    bool part = false;
    double tWhole = 0.0;

    Vec3 at(double t) const { return origin + dir * t; }
};

/// Rays a packet of coherent rays holds at most: a 4x4 block of pixels' camera rays for one
/// sample (render/PacketWalk.h), one to a vector lane.
constexpr int kPacket = 16;
/// Rays the tracer hands the scene at once (Scene::intersectPacket): a block's camera rays for up
/// to kBatch / kPacket samples, or the shadow or reflected rays of their hits. Objects take them
/// a packet at a time, but an isosurface's lanes take the next ray as each finishes its own
/// (render/IsosurfaceLanes.cpp), and so are kept busy. It sizes the tracer's arrays at every
/// bounce: at max_depth 64 its recursion takes 2-3 MB of stack, within oneTBB's 4 MB a worker
/// thread (128 rays, measured 1-2% quicker, took 3-4 MB).
constexpr int kBatch = 4 * kPacket;

class Object;

struct Hit {
    double t = std::numeric_limits<double>::infinity();
    const Object* object = nullptr;
    int part = -1;            ///< the object's own: a mesh's triangle, a box's face
    double u = 0.0, v = 0.0;  ///< the object's own: barycentric coordinates in a triangle
    // Filled in only for the closest hit, by Object::surface():
    Vec3 pointWS;
    Vec3 normalWS;  ///< unit, pointing out of the solid
    Vec3 color;     ///< the surface's base color at the point
};

}  // namespace volt
