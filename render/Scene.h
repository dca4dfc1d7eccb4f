#pragma once
// A scene ready to render, created from its description: the camera, the lights and the objects
// with their render-side data (volumes copied into BrickFields).
//
//   volt::Scene scene = volt::buildScene(volt::loadSceneDesc("scene.toml"));  // render/SceneBuild.h
//   volt::Hit hit;
//   if (scene.intersect(ray, hit)) ...

#include "render/Camera.h"
#include "render/Object.h"
#include "render/SeenVolume.h"
#include "render/SceneDesc.h"

#include <algorithm>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace volt {

struct Scene {
    ImageDesc image;
    RenderDesc render;
    Camera camera;
    std::vector<Light> lights;
    std::vector<std::unique_ptr<Object>> objects;  ///< added with add()
    std::vector<openvdb::BBoxd> bounds;            ///< of each object, world space (infinite for planes)

    std::vector<std::unique_ptr<SeenVolume>> projections;  ///< volumes seen through (mip, average, composite)
    std::vector<openvdb::BBoxd> projectionBounds;

    /// What the build decided that the user should hear of ("[camera] fit leaves out the
    /// polygon 'floor' ..."), and what they may ask to see (the camera fit chose, as scene keys).
    std::vector<std::string> notes, details;

    void add(std::unique_ptr<Object> object) {
        bounds.push_back(object->boundsWS());
        objects.push_back(std::move(object));
    }
    void add(std::unique_ptr<SeenVolume> projection) {
        projectionBounds.push_back(projection->boundsWS());
        projections.push_back(std::move(projection));
    }

    /// Closest hit with ray.tMin < t < ray.tMax among the objects for which `accept` is true.
    template <typename Accept>
    bool intersect(const Ray& ray, Hit& hit, Accept accept) const;
    bool intersect(const Ray& ray, Hit& hit) const {
        return intersect(ray, hit, [](const Object& o) { return o.effects.visible; });
    }
    /// intersect(rays[r], hits[r], accept) for n <= kBatch rays (a block of pixels' camera rays,
    /// or the shadow or reflected rays from their hits), with found[r] its result: objects that
    /// can share work between rays do (Object::intersectPacket).
    template <typename Accept>
    void intersectPacket(const Ray* rays, Hit* hits, bool* found, int n, Accept accept) const;
    void intersectPacket(const Ray* rays, Hit* hits, bool* found, int n) const {
        intersectPacket(rays, hits, found, n, [](const Object& o) { return o.effects.visible; });
    }
};

/// Where the ray enters box within (tMin, tMax), or false if it misses; inverse holds
/// 1 / ray.dir on each axis, worked out once for all the boxes a ray is tested against.
inline bool boxEntry(const Ray& ray, const openvdb::Vec3d& inverse, const openvdb::BBoxd& box,
                     double& entry) {
    double t0 = ray.tMin, t1 = ray.tMax;
    for (int a = 0; a < 3; ++a) {
        if (ray.dir[a] == 0.0) {
            if (ray.origin[a] < box.min()[a] || ray.origin[a] > box.max()[a]) return false;
            continue;
        }
        double ta = (box.min()[a] - ray.origin[a]) * inverse[a],
               tb = (box.max()[a] - ray.origin[a]) * inverse[a];
        if (ta > tb) std::swap(ta, tb);
        if (ta > t0) t0 = ta;  // NaN-safe for infinite boxes: a comparison with NaN keeps t0
        if (tb < t1) t1 = tb;
        if (t0 > t1) return false;
    }
    entry = t0;
    return true;
}
inline openvdb::Vec3d inverseOf(const openvdb::Vec3d& d) { return {1.0 / d[0], 1.0 / d[1], 1.0 / d[2]}; }


// The casting order of the paper's Fig. 6: objects whose bounding boxes the ray meets, nearest
// box first; once the closest hit so far (D_min) is nearer than the next box, the rest are
// skipped. Each object is also handed D_min, so its own search ends there. A ray that takes any
// hit (ray.anyHit) stops at the first object that reports one.
template <typename Accept>
bool Scene::intersect(const Ray& ray, Hit& hit, Accept accept) const {
    struct Candidate {
        double entry;
        const Object* object;
    };
    Candidate candidates[64];
    std::vector<Candidate> more;
    std::size_t n = 0;
    const openvdb::Vec3d inverse = inverseOf(ray.dir);
    for (std::size_t i = 0; i < objects.size(); ++i) {
        if (!accept(*objects[i])) continue;
        double entry;
        if (!boxEntry(ray, inverse, bounds[i], entry)) continue;
        if (n < 64)
            candidates[n++] = {entry, objects[i].get()};
        else
            more.push_back({entry, objects[i].get()});
    }
    Candidate* begin = candidates;
    Candidate* end = candidates + n;
    if (!more.empty()) {
        more.insert(more.begin(), candidates, candidates + n);
        begin = more.data(), end = more.data() + more.size();
    }
    std::sort(begin, end, [](const Candidate& a, const Candidate& b) { return a.entry < b.entry; });
    bool found = false;
    for (Candidate* c = begin; c != end && c->entry < hit.t; ++c) {
        found |= c->object->intersect(ray, hit);
        if (found && ray.anyHit) break;
    }
    return found;
}

// As intersect(), object by object for the whole packet: the objects in the order of the
// packet's nearest entry into their boxes, each given the rays that enter its box before their
// closest hit so far (and, of rays that take any hit, those without one yet).
template <typename Accept>
void Scene::intersectPacket(const Ray* rays, Hit* hits, bool* found, int n, Accept accept) const {
    std::fill(found, found + n, false);
    openvdb::Vec3d inverse[kBatch];
    for (int r = 0; r < n; ++r) inverse[r] = inverseOf(rays[r].dir);
    struct Candidate {
        double entry;
        std::size_t object;
    };
    // Kept per thread: allocating for each batch of camera rays was a cost per pixel.
    thread_local std::vector<Candidate> candidates;
    thread_local std::vector<double> entries;
    candidates.clear();
    entries.resize(objects.size() * std::size_t(n));
    for (std::size_t i = 0; i < objects.size(); ++i) {
        if (!accept(*objects[i])) continue;
        double nearest = std::numeric_limits<double>::infinity();
        for (int r = 0; r < n; ++r) {
            double& entry = entries[i * std::size_t(n) + r];
            if (!boxEntry(rays[r], inverse[r], bounds[i], entry)) entry = std::numeric_limits<double>::infinity();
            nearest = std::min(nearest, entry);
        }
        if (nearest < std::numeric_limits<double>::infinity()) candidates.push_back({nearest, i});
    }
    std::sort(candidates.begin(), candidates.end(),
              [](const Candidate& a, const Candidate& b) { return a.entry < b.entry; });
    for (const Candidate& c : candidates) {
        int which[kBatch], count = 0;
        for (int r = 0; r < n; ++r)
            if (entries[c.object * std::size_t(n) + r] < hits[r].t && !(found[r] && rays[r].anyHit))
                which[count++] = r;
        if (count > 0) objects[c.object]->intersectPacket(rays, hits, which, count, found);
    }
}

}  // namespace volt
