#pragma once
// A triangle mesh as a geometric object, intersected through Embree's BVH in the mesh's own
// frame, ray by ray or 16 camera rays at once. Normals are interpolated from angle-weighted vertex normals; the color is the mesh's
// (vertex colors x material x texture) times the material color, or the material color alone.
//
//   auto m = std::make_unique<volt::MeshObject>(worldFromObject, volt::readMesh("bunny.obj"));

#include "render/Geometry.h"
#include "mesh/TriangleMesh.h"

#include <memory>

namespace volt {

class MeshObject final : public Geometric {
public:
    /// Throws std::runtime_error if Embree cannot build the mesh's BVH.
    MeshObject(const Affine& worldFromObject, TriangleMesh mesh);
    ~MeshObject() override;

private:
    bool hitLocal(const Vec3& o, const Vec3& d, double t0, double t1, double& t, Hit& hit) const override;
    /// Embree's test of 16 rays at once (rtcIntersect16).
    void hitLocalPacket(const Vec3* o, const Vec3* d, const double* t0, const double* t1, int count, bool* found,
                        double* t, Hit* hits) const override;
    Vec3 normalLocal(const Vec3& p, const Hit& hit) const override;
    Vec3 colorAt(const Hit& hit) const override;
    openvdb::BBoxd boundsLocal() const override { return mesh_.bounds(); }

    struct Bvh;
    TriangleMesh mesh_;
    std::vector<Vec3> vertexNormals_;
    std::unique_ptr<Bvh> bvh_;
};

}  // namespace volt
