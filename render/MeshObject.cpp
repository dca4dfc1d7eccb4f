#include "render/MeshObject.h"

#include <embree3/rtcore.h>

#include <dlfcn.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace volt {

namespace {

// Embree, loaded when the first mesh object is made rather than at every start of volt: mapping
// it and binding its symbols is 3 ms of the 40 ms a small render takes (docs/performance.md).
struct Embree {
    decltype(&rtcNewDevice) newDevice;
    decltype(&rtcNewGeometry) newGeometry;
    decltype(&rtcSetNewGeometryBuffer) setNewGeometryBuffer;
    decltype(&rtcCommitGeometry) commitGeometry;
    decltype(&rtcReleaseGeometry) releaseGeometry;
    decltype(&rtcNewScene) newScene;
    decltype(&rtcAttachGeometry) attachGeometry;
    decltype(&rtcCommitScene) commitScene;
    decltype(&rtcReleaseScene) releaseScene;
    decltype(&rtcIntersect1) intersect1;
    decltype(&rtcIntersect16) intersect16;
    RTCDevice device = nullptr;  ///< one for the process; a scene per mesh
};

const Embree& embree() {
    static const Embree api = [] {
        Embree e{};
        void* lib = dlopen("libembree3.so.3", RTLD_NOW | RTLD_LOCAL);
        if (!lib) throw std::runtime_error(std::string("Embree could not be loaded (") + dlerror() + ")");
        auto get = [lib](auto& f, const char* name) {
            f = reinterpret_cast<std::remove_reference_t<decltype(f)>>(dlsym(lib, name));
            if (!f) throw std::runtime_error(std::string("Embree lacks ") + name);
        };
        get(e.newDevice, "rtcNewDevice"), get(e.newGeometry, "rtcNewGeometry");
        get(e.setNewGeometryBuffer, "rtcSetNewGeometryBuffer"), get(e.commitGeometry, "rtcCommitGeometry");
        get(e.releaseGeometry, "rtcReleaseGeometry"), get(e.newScene, "rtcNewScene");
        get(e.attachGeometry, "rtcAttachGeometry"), get(e.commitScene, "rtcCommitScene");
        get(e.releaseScene, "rtcReleaseScene"), get(e.intersect1, "rtcIntersect1");
        get(e.intersect16, "rtcIntersect16");
        e.device = e.newDevice(nullptr);
        if (!e.device) throw std::runtime_error("Embree could not start");
        return e;
    }();
    return api;
}

}  // namespace

struct MeshObject::Bvh {
    RTCScene scene = nullptr;
    ~Bvh() {
        if (scene) embree().releaseScene(scene);
    }
};

MeshObject::MeshObject(const Affine& worldFromObject, TriangleMesh mesh)
    : Geometric(worldFromObject),
      mesh_(std::move(mesh)),
      vertexNormals_(angleWeightedVertexNormals(mesh_.positions, mesh_.triangles)),
      bvh_(std::make_unique<Bvh>()) {
    const Embree& e = embree();
    // Embree takes float coordinates; the hit's t is refined nowhere, which is well within a
    // float's precision of the mesh's own size.
    RTCGeometry geom = e.newGeometry(e.device, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* v = static_cast<float*>(e.setNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                         3 * sizeof(float), mesh_.positions.size()));
    auto* f = static_cast<unsigned*>(e.setNewGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                            3 * sizeof(unsigned), mesh_.triangles.size()));
    if (!v || !f) {
        e.releaseGeometry(geom);
        throw std::runtime_error("Embree could not allocate the mesh");
    }
    for (std::size_t i = 0; i < mesh_.positions.size(); ++i)
        for (int a = 0; a < 3; ++a) v[3 * i + a] = static_cast<float>(mesh_.positions[i][a]);
    for (std::size_t t = 0; t < mesh_.triangles.size(); ++t)
        for (int k = 0; k < 3; ++k) f[3 * t + k] = mesh_.triangles[t][k];
    e.commitGeometry(geom);
    bvh_->scene = e.newScene(e.device);
    e.attachGeometry(bvh_->scene, geom);
    e.releaseGeometry(geom);
    e.commitScene(bvh_->scene);
}

MeshObject::~MeshObject() = default;

bool MeshObject::hitLocal(const Vec3& o, const Vec3& d, double t0, double t1, double& t, Hit& hit) const {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    RTCRayHit rh;
    rh.ray.org_x = float(o[0]), rh.ray.org_y = float(o[1]), rh.ray.org_z = float(o[2]);
    rh.ray.dir_x = float(d[0]), rh.ray.dir_y = float(d[1]), rh.ray.dir_z = float(d[2]);
    rh.ray.tnear = float(t0);
    rh.ray.tfar = std::isfinite(t1) ? float(t1) : std::numeric_limits<float>::infinity();
    rh.ray.mask = ~0u;
    rh.ray.flags = 0;
    rh.ray.time = 0.0f;
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    embree().intersect1(bvh_->scene, &context, &rh);
    if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return false;
    t = rh.ray.tfar;
    hit.part = static_cast<int>(rh.hit.primID);
    hit.u = rh.hit.u;
    hit.v = rh.hit.v;
    return t > t0 && t < t1;
}

void MeshObject::hitLocalPacket(const Vec3* o, const Vec3* d, const double* t0, const double* t1, int count,
                                bool* found, double* t, Hit* hits) const {
    static_assert(kPacket <= 16);
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;  // camera rays of a block of pixels
    alignas(64) RTCRayHit16 rh;
    alignas(64) int valid[16];
    for (int w = 0; w < 16; ++w) {
        valid[w] = w < count ? -1 : 0;
        const int r = w < count ? w : 0;  // idle lanes hold a copy of the first ray
        rh.ray.org_x[w] = float(o[r][0]), rh.ray.org_y[w] = float(o[r][1]), rh.ray.org_z[w] = float(o[r][2]);
        rh.ray.dir_x[w] = float(d[r][0]), rh.ray.dir_y[w] = float(d[r][1]), rh.ray.dir_z[w] = float(d[r][2]);
        rh.ray.tnear[w] = float(t0[r]);
        rh.ray.tfar[w] = std::isfinite(t1[r]) ? float(t1[r]) : std::numeric_limits<float>::infinity();
        rh.ray.mask[w] = ~0u, rh.ray.flags[w] = 0, rh.ray.time[w] = 0.0f, rh.ray.id[w] = unsigned(w);
        rh.hit.geomID[w] = RTC_INVALID_GEOMETRY_ID;
    }
    embree().intersect16(valid, bvh_->scene, &context, &rh);
    for (int w = 0; w < count; ++w) {
        found[w] = false;
        if (rh.hit.geomID[w] == RTC_INVALID_GEOMETRY_ID) continue;
        t[w] = rh.ray.tfar[w];
        hits[w].part = static_cast<int>(rh.hit.primID[w]);
        hits[w].u = rh.hit.u[w];
        hits[w].v = rh.hit.v[w];
        found[w] = t[w] > t0[w] && t[w] < t1[w];
    }
}

Vec3 MeshObject::normalLocal(const Vec3&, const Hit& hit) const {
    const openvdb::Vec3I& tri = mesh_.triangles[hit.part];
    const Vec3 n = vertexNormals_[tri[0]] * (1.0 - hit.u - hit.v) + vertexNormals_[tri[1]] * hit.u +
                   vertexNormals_[tri[2]] * hit.v;
    if (n.length() > 0.0) return n;
    return (mesh_.positions[tri[1]] - mesh_.positions[tri[0]])
        .cross(mesh_.positions[tri[2]] - mesh_.positions[tri[0]]);
}

Vec3 MeshObject::colorAt(const Hit& hit) const {
    if (!mesh_.hasColor()) return material.color;
    const openvdb::Vec3s c = mesh_.colorAt(static_cast<std::size_t>(hit.part), hit.u, hit.v);
    return Vec3(c[0] * material.color[0], c[1] * material.color[1], c[2] * material.color[2]);
}

}  // namespace volt
