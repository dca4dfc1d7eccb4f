#pragma once
// What the ray tracer can intersect. Each kind (volume isosurfaces, geometric shapes, meshes)
// implements a cheap hit test and, for the winning hit only, its surface data.

#include "render/Ray.h"

#include <openvdb/Types.h>

#include <optional>
#include <string>

namespace volt {

struct Material {
    Vec3 color{0.8, 0.8, 0.8};
    std::optional<double> ambient;  ///< k_a; none: the same as diffuse (the paper's I_a k_d)
    double diffuse = 0.7;
    double specular = 0.0;
    double shininess = 20.0;
    double reflection = 0.0;    ///< k_r: weight of the mirror ray
    double transmission = 0.0;  ///< k_t: weight of the refracted ray, and what a shadow ray keeps
    double ior = 1.0;           ///< index of refraction inside the solid

    double ambientCoefficient() const { return ambient.value_or(diffuse); }
};

struct Effects {
    bool castShadows = true;
    bool receiveShadows = true;
    bool visible = true;               ///< to camera rays
    bool visibleInReflections = true;  ///< to reflected and refracted rays
};

class Object {
public:
    virtual ~Object() = default;

    /// The nearest hit with ray.tMin < t < ray.tMax; sets hit.t and hit.object.
    virtual bool intersect(const Ray& ray, Hit& hit) const = 0;
    /// intersect() for the rays rays[which[0..count)] of a batch (count <= kBatch) of coherent
    /// rays (camera rays of a block of pixels), each with its own hit; found[r] is set where ray r
    /// hits. An object that can share work between the rays overrides it (render/PacketWalk.h);
    /// rays r / kPacket alike are a packet, as a block's camera rays for one sample.
    virtual void intersectPacket(const Ray* rays, Hit* hits, const int* which, int count, bool* found) const {
        for (int w = 0; w < count; ++w) found[which[w]] |= intersect(rays[which[w]], hits[which[w]]);
    }
    /// Fills hit.pointWS, hit.normalWS and hit.color for a hit this object reported.
    virtual void surface(const Ray& ray, Hit& hit) const = 0;
    virtual openvdb::BBoxd boundsWS() const = 0;

    std::string name;
    Material material;
    Effects effects;
};

}  // namespace volt
