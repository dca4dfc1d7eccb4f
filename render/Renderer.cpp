#include "render/Renderer.h"

#include "render/PixelSampler.h"

#include "render/BatchArray.h"
#include "render/Isosurface.h"
#include "render/VolumeMix.h"
#include "util/CpuPath.h"
#include "util/Progress.h"

#include <tbb/blocked_range2d.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>
#include <xmmintrin.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <vector>

namespace volt {

// Pixels along a tile's edge: a task of 16x16 pixels, or smaller for a small image, so that
// every thread has a few tiles (a 16x16 image was one task, on one core).
int renderTileSize(int width, int height, int threads) {
    const int wanted = 4 * threads;
    int tile = 16;
    while (tile > 1 && ((width + tile - 1) / tile) * ((height + tile - 1) / tile) < wanted) tile /= 2;
    return tile;
}

namespace {

// A few ulps of the scene's size, to start secondary rays off the surface they leave.
double sceneEpsilon(const Scene& scene) {
    openvdb::BBoxd box;
    for (const openvdb::BBoxd& b : scene.bounds)
        if (std::isfinite(b.extents().length())) box.expand(b);
    return 1e-5 * std::max(1.0, box.empty() ? 1.0 : box.extents().length());
}

// What each camera ray's color counts for in its pixel: all of it.
constexpr std::array<double, kBatch> kWholeWeights = [] {
    std::array<double, kBatch> w{};
    w.fill(1.0);
    return w;
}();

// The direction d mirrored about the unit normal n.
Vec3 mirrored(const Vec3& d, const Vec3& n) { return d + n * (2.0 * -n.dot(d)); }

// Whitted-style recursion over the paper's surface model (Eq. 2 of Sobierajski and Kaufman, "Volumetric Ray
// Tracing", 1994), a packet of rays at a time: a block of pixels' camera rays, then the shadow
// rays to each light from their hits, their reflected rays, and so on down, each set of rays
// intersected together (Scene::intersectPacket), so that an isosurface marches them in vector
// lanes (render/IsosurfaceLanes.cpp). Each ray's color is the sum a ray alone would get, term
// by term in the same order.
class Tracer {
public:
    Tracer(const Scene& scene, double eps) : scene_(scene), eps_(eps) {}

    /// The colors that n <= kBatch rays bring back; `primary` rays see objects visible to the
    /// camera, the rest those visible in reflections. weights[r]: what ray r's color counts for
    /// in its pixel. hitSomething[r], where given: whether ray r met a surface or a volume.
    void trace(const Ray* rays, int n, int depth, bool primary, const double* weights, Vec3* colors,
               bool* hitSomething = nullptr) const {
        BatchArray<Hit> hits(n);
        bool found[kBatch];
        if (primary)
            intersect(rays, hits, found, n, true, [](const Object& o) { return o.effects.visible; });
        else
            intersect(rays, hits, found, n, false,
                      [](const Object& o) { return o.effects.visibleInReflections; });
        traced(rays, hits, found, n, depth, primary, weights, colors, hitSomething);
    }

    /// trace() once the rays' closest hits are known (found[r]: whether ray r has one), as a
    /// packet of camera rays finds them together. sampleSeen[r], where given: what ray r saw.
    void traced(const Ray* rays, Hit* hits, const bool* found, int n, int depth, bool primary,
                const double* weights, Vec3* colors, bool* hitSomething,
                SampleSeen* sampleSeen = nullptr) const {
        // Eq. 3: the volumes in front of the closest surface, then the surface through them.
        const auto seen = [primary](const SeenVolume& p) {
            return primary ? p.effects.visible : p.effects.visibleInReflections;
        };
        double through[kBatch], tEnd[kBatch], key[kBatch];
        for (int r = 0; r < n; ++r) tEnd[r] = hits[r].t, key[r] = sampleSeen ? sampleSeen[r].key : 0.0;
        throughVolumes(rays, tEnd, n, seen, colors, through, sampleSeen ? key : nullptr);
        int shaded[kBatch], count = 0;
        for (int r = 0; r < n; ++r) {
            if (sampleSeen) sampleSeen[r].key = key[r];
            if (hitSomething) hitSomething[r] = found[r] || through[r] < 1.0;
            if (sampleSeen) sampleSeen[r].through = found[r] || through[r] <= 1e-4 ? 0.0 : through[r];
            if (through[r] <= 1e-4) continue;
            if (found[r])
                shaded[count++] = r;
            else
                colors[r] = colors[r] + scene_.render.background * through[r];
        }
        if (count == 0) return;
        Vec3 surface[kBatch];
        shade(rays, hits, shaded, count, depth, weights, surface);
        for (int k = 0; k < count; ++k)
            colors[shaded[k]] = colors[shaded[k]] + surface[k] * through[shaded[k]];
    }

private:
    // Scene::intersectPacket for camera rays, as for the blocks' (so that every path finds the
    // same hits: a packet's walk may move where a march samples by a rounding), and for other
    // rays where packets pay (an isosurface marches them in vector lanes); else Scene::intersect
    // ray by ray.
    template <typename Accept>
    void intersect(const Ray* rays, Hit* hits, bool* found, int n, bool primary, Accept accept) const {
        if (n > 1 && (primary || packets_)) return scene_.intersectPacket(rays, hits, found, n, accept);
        for (int r = 0; r < n; ++r) found[r] = scene_.intersect(rays[r], hits[r], accept);
    }

    // The volumes seen through along each of n rays, ray r before tEnd[r], mixed in depth order
    // (Eq. 3 and 4): the light they add in colors[r], and in through[r] the fraction of what lies
    // behind that still shows; keys[r], where given and the ray crosses a volume, the segment's
    // VolumeSegment::key. A volume that rays cross alone takes them together
    // (SeenVolume::integratePacket).
    template <typename Accept>
    void throughVolumes(const Ray* rays, const double* tEnd, int n, Accept accept, Vec3* colors, double* through,
                        double* keys = nullptr) const {
        auto keep = [&](int r, const VolumeSegment& seen) {
            colors[r] = seen.color, through[r] = 1.0 - seen.alpha;
            if (keys) keys[r] = seen.key;
        };
        std::fill(colors, colors + n, Vec3(0.0));
        std::fill(through, through + n, 1.0);
        if (scene_.projections.empty()) return;
        int alone[kBatch];  // the one volume ray r crosses; -1 for none or several
        for (int r = 0; r < n; ++r) {
            alone[r] = -1;
            const SeenVolume* crossed[16];
            std::size_t m = 0;
            const openvdb::Vec3d inverse = inverseOf(rays[r].dir);
            for (std::size_t i = 0; i < scene_.projections.size() && m < 16; ++i) {
                double entry;
                if (accept(*scene_.projections[i]) &&
                    boxEntry(rays[r], inverse, scene_.projectionBounds[i], entry) && entry < tEnd[r])
                    crossed[m++] = scene_.projections[i].get(), alone[r] = int(i);
            }
            if (m > 1) {
                alone[r] = -1;
                keep(r, mixVolumes({crossed, m}, rays[r], tEnd[r], scene_.lights, scene_.render.ambient));
            }
        }
        for (std::size_t i = 0; i < scene_.projections.size(); ++i) {
            BatchArray<Ray> group(n);
            double ends[kBatch];
            int which[kBatch], m = 0;
            for (int r = 0; r < n; ++r)
                if (alone[r] == int(i)) group[m] = rays[r], ends[m] = tEnd[r], which[m++] = r;
            if (m == 0) continue;
            BatchArray<VolumeSegment> seen(m);
            scene_.projections[i]->integratePacket(group, ends, m, scene_.lights, scene_.render.ambient, seen);
            for (int k = 0; k < m; ++k) keep(which[k], seen[k]);
        }
    }

    // The fraction of a light that reaches each lit point (receivers[k]'s p[k], the light toward
    // toLight[k] at distance[k]): each shadow-casting surface on the way passes its transmission
    // (and its color: a red pane casts red light).
    void lightFractions(const Object* const* receivers, const Vec3* p, const Vec3* toLight,
                        const double* distance, int n, Vec3* fraction) const {
        auto castsShadow = [](const Object& o) { return o.effects.castShadows; };
        // Eq. 4 for the volumes seen through: what their opacity lets pass.
        BatchArray<Ray> toward(n);
        double through[kBatch], ends[kBatch];
        int lit[kBatch], m = 0;
        for (int k = 0; k < n; ++k) {
            fraction[k] = Vec3(1.0);
            if (!receivers[k]->effects.receiveShadows) continue;
            toward[m] = Ray{p[k], toLight[k], eps_, distance[k] - eps_}, ends[m] = distance[k], lit[m++] = k;
        }
        Vec3 added[kBatch];
        throughVolumes(
            toward, ends, m, [](const SeenVolume& v) { return v.effects.castShadows; }, added, through);
        BatchArray<Ray> shadows(m);
        int cast[kBatch], count = 0;
        for (int i = 0; i < m; ++i) {
            if (through[i] <= 1e-4) {
                fraction[lit[i]] = Vec3(0.0);
                continue;
            }
            // Most blockers are opaque: any of them settles it without finding the nearest.
            Ray& shadow = shadows[count];
            shadow = toward[i];
            shadow.anyHit = true;
            cast[count++] = i;
        }
        BatchArray<Hit> first(count);
        bool blocked[kBatch];
        intersect(shadows, first, blocked, count, false, castsShadow);
        for (int i = 0; i < count; ++i) {
            Vec3 pass(1.0);
            if (blocked[i])
                pass = first[i].object->material.transmission <= 0.0 ? Vec3(0.0) : pastBlockers(shadows[i]);
            fraction[lit[cast[i]]] = pass * through[cast[i]];
        }
    }

    // The fraction of a light that passes the surfaces along a shadow ray that meets a
    // transmissive one: each in turn, nearest first.
    Vec3 pastBlockers(Ray shadow) const {
        auto castsShadow = [](const Object& o) { return o.effects.castShadows; };
        Vec3 pass(1.0);
        shadow.anyHit = false;
        for (int crossings = 0; crossings < 32; ++crossings) {
            Hit blocker;
            if (!scene_.intersect(shadow, blocker, castsShadow)) return pass;
            const Material& m = blocker.object->material;
            if (m.transmission <= 0.0) return Vec3(0.0);
            blocker.object->surface(shadow, blocker);
            pass = pass * blocker.color * std::min(1.0, m.transmission);
            if (pass[0] + pass[1] + pass[2] < 1e-4) return Vec3(0.0);
            shadow.tMin = blocker.t + eps_;
        }
        return Vec3(0.0);
    }

    // A secondary ray is traced only while it counts for at least a step of an 8-bit pixel (as
    // POV-Ray's adc_bailout): with reflection + transmission <= 1 at every surface, at most 256
    // rays a depth follow one camera ray, instead of 2^depth.
    static constexpr double kLeastWeight = 1.0 / 256.0;

    // The colors of the surfaces that rays[which[k]] hit, into result[k].
    void shade(const Ray* rays, Hit* hits, const int* which, int n, int depth, const double* weights,
               Vec3* result) const {
        Vec3 normal[kBatch], point[kBatch];
        const Object* objects[kBatch];
        for (int k = 0; k < n; ++k) {
            const Ray& ray = rays[which[k]];
            Hit& hit = hits[which[k]];
            objects[k] = hit.object;
            hit.object->surface(ray, hit);
            const bool entering = hit.normalWS.dot(ray.dir) < 0.0;
            normal[k] = entering ? hit.normalWS : -hit.normalWS;  // the side the ray sees
            point[k] = hit.pointWS + normal[k] * eps_;
            result[k] = scene_.render.ambient * hit.object->material.ambientCoefficient() * hit.color;
        }
        for (const Light& light : scene_.lights) {
            Vec3 toLight[kBatch], fraction[kBatch];
            double distance[kBatch], attenuation[kBatch], nl[kBatch];
            const Object* receivers[kBatch];
            Vec3 points[kBatch];
            int lit[kBatch], count = 0;
            for (int k = 0; k < n; ++k) {
                const Vec3& p = point[k];
                Vec3 to;
                double d, a = 1.0;
                if (light.type == Light::Type::Point) {
                    to = light.position - p;
                    d = to.length();
                    if (d == 0.0) continue;
                    to /= d;
                    const Vec3& c = light.attenuation;
                    a = 1.0 / (c[0] + c[1] * d + c[2] * d * d);
                } else {
                    to = -light.direction;
                    d = std::numeric_limits<double>::infinity();
                }
                const double cosine = normal[k].dot(to);
                if (cosine <= 0.0) continue;
                toLight[count] = to, distance[count] = d, attenuation[count] = a, nl[count] = cosine;
                receivers[count] = objects[k], points[count] = p;
                lit[count++] = k;
            }
            if (count == 0) continue;
            lightFractions(receivers, points, toLight, distance, count, fraction);
            for (int i = 0; i < count; ++i) {
                const Vec3& s = fraction[i];
                if (s[0] + s[1] + s[2] == 0.0) continue;
                const int k = lit[i];
                const Ray& ray = rays[which[k]];
                const Hit& hit = hits[which[k]];
                const Material& m = objects[k]->material;
                const Vec3 h = (toLight[i] - ray.dir).unitSafe();
                const double spec = m.specular > 0.0
                                        ? m.specular * std::pow(std::max(0.0, normal[k].dot(h)), m.shininess)
                                        : 0.0;
                result[k] += light.color * s * (light.intensity * attenuation[i]) *
                             (hit.color * (m.diffuse * nl[i]) + Vec3(spec));
            }
        }
        if (depth >= scene_.render.maxDepth) return;
        // The reflected rays, then the refracted (or, past the critical angle, reflected) ones,
        // each set traced together.
        BatchArray<Ray> next(n);
        double weight[kBatch];
        Vec3 tint[kBatch], color[kBatch];
        double scale[kBatch];
        int from[kBatch], count = 0;
        auto traceNext = [&] {
            if (count == 0) return;
            trace(next, count, depth + 1, false, weight, color);
            for (int i = 0; i < count; ++i) result[from[i]] += color[i] * tint[i] * scale[i];
            count = 0;
        };
        for (int k = 0; k < n; ++k) {
            const Material& m = objects[k]->material;
            const double w = weights[which[k]] * m.reflection;
            if (m.reflection <= 0.0 || w < kLeastWeight) continue;
            next[count] = Ray{point[k], mirrored(rays[which[k]].dir, normal[k]).unitSafe(), 0.0},
            weight[count] = w;
            tint[count] = Vec3(1.0), scale[count] = m.reflection, from[count++] = k;
        }
        traceNext();
        for (int k = 0; k < n; ++k) {
            const Material& m = objects[k]->material;
            const double w = weights[which[k]] * m.transmission;
            if (m.transmission <= 0.0 || w < kLeastWeight) continue;
            const Ray& ray = rays[which[k]];
            const Hit& hit = hits[which[k]];
            // Snell's law; past the critical angle the light is reflected whole.
            const bool entering = hit.normalWS.dot(ray.dir) < 0.0;
            const double cosi = -normal[k].dot(ray.dir), eta = entering ? 1.0 / m.ior : m.ior;
            const double root = 1.0 - eta * eta * (1.0 - cosi * cosi);
            if (root >= 0.0) {
                const Vec3 refracted =
                    (ray.dir * eta + normal[k] * (eta * cosi - std::sqrt(root))).unitSafe();
                next[count] = Ray{hit.pointWS - normal[k] * eps_, refracted, 0.0};
                tint[count] = hit.color;
            } else {
                next[count] = Ray{point[k], mirrored(ray.dir, normal[k]).unitSafe(), 0.0};
                tint[count] = Vec3(1.0);
            }
            scale[count] = m.transmission, weight[count] = w, from[count++] = k;
        }
        traceNext();
    }

    const Scene& scene_;
    double eps_;
    bool packets_ = lanesPay();  // where they do not, packets of secondary rays cost more than rays alone
};

// Per-pixel jitter from a hash, so that images do not depend on the thread schedule.
double jitter(std::uint32_t x, std::uint32_t y, std::uint32_t s, std::uint32_t axis) {
    std::uint32_t h = x * 0x8da6b343u ^ y * 0xd8163841u ^ s * 0xcb1ab31fu ^ axis * 0x165667b1u;
    h ^= h >> 16, h *= 0x7feb352du, h ^= h >> 15, h *= 0x846ca68bu, h ^= h >> 16;
    return (h >> 8) * (1.0 / 16777216.0);
}

}  // namespace

Image render(const Scene& scene, const std::string& progressLabel, const RenderControl* control) {
    const int width = scene.image.width, height = scene.image.height, spp = scene.image.samples;
    const bool adaptive = scene.image.adaptive > 0.0 && spp > 1;
    const PixelSampler sampler(spp);
    const Tracer tracer(scene, sceneEpsilon(scene));
    // Where each sample goes to sampleDone, the pixels are not kept: the image returned is empty.
    const auto* sampleDone = control && control->sampleDone && !adaptive ? &control->sampleDone : nullptr;
    Image image(sampleDone ? 0 : width, sampleDone ? 0 : height);
    const int tile = control && control->tileSize > 0
                         ? control->tileSize
                         : renderTileSize(width, height, tbb::this_task_arena::max_concurrency());
    const int tilesX = (width + tile - 1) / tile, tilesY = (height + tile - 1) / tile;
    Progress progress(progressLabel, std::uint64_t(tilesX) * tilesY * (adaptive ? 2 : 1),
                      !progressLabel.empty());

    // Sample s of pixel (x, y) as a camera ray; one sample alone is the pixel's center.
    const PixelSampler center(1);
    auto cameraRay = [&](int x, int y, int s, int n) {
        double sx, sy;
        (n == 1 ? center : sampler)
            .position(
                s, [&](int axis) { return jitter(x, y, s, axis); }, sx, sy);
        Ray ray = scene.camera.generate(x + sx, y + sy);
        if (control && control->cutCameraRay) control->cutCameraRay(ray);
        return ray;
    };
    auto store = [&](int x, int y, const Vec3& sum, int hits, int n) {
        float* px = image.pixel(x, y);
        for (int c = 0; c < 3; ++c) px[c] = static_cast<float>(sum[c] / n);
        image.alpha[std::size_t(y) * width + x] = float(hits) / n;
    };
    // visitTile(x0, y0, x1, y1) for each tile (or each tile dealt to this process), in parallel.
    auto eachTile = [&](auto visitTile) {
        auto oneTile = [&](int tx, int ty) {
            const int x0 = tx * tile, x1 = std::min(width, x0 + tile), y0 = ty * tile, y1 = std::min(height, y0 + tile);
            visitTile(x0, y0, x1, y1);
            progress.advance();
            if (control && control->tileDone) control->tileDone(image, TileRect{x0, y0, x1, y1});
        };
        auto stopped = [&] { return control && control->cancelled && control->cancelled(); };
        if (control && control->nextTile) {
            tbb::parallel_for(0, tbb::this_task_arena::max_concurrency(), [&](int) {
                _MM_SET_FLUSH_ZERO_MODE(_MM_FLUSH_ZERO_ON);
                for (int t; !stopped() && control->nextTile(t) && t < tilesX * tilesY;) oneTile(t % tilesX, t / tilesX);
            });
            return;
        }
        tbb::parallel_for(tbb::blocked_range2d<int>(0, tilesY, 1, 0, tilesX, 1),
                          [&](const tbb::blocked_range2d<int>& r) {
                              _MM_SET_FLUSH_ZERO_MODE(_MM_FLUSH_ZERO_ON);
                              for (int ty = r.rows().begin(); ty != r.rows().end(); ++ty)
                                  for (int tx = r.cols().begin(); tx != r.cols().end(); ++tx) {
                                      if (stopped()) return;
                                      oneTile(tx, ty);
                                  }
                          });
    };
    // The camera rays of blocks of 4x4 pixels, a packet a block and sample, kBatch / kPacket
    // packets traced together (Scene::intersectPacket): a block's samples 4 at a time, or the
    // samples of up to 4 blocks. Sample sampleOf(x, y, k) of each pixel for k < count, each added
    // to its pixel in k's order: done(x, y, sum, hits) once a pixel has them all.
    constexpr int kBlock = 4, kPackets = kBatch / kPacket;
    static_assert(kBlock * kBlock == kPacket && kBatch % kPacket == 0);
    auto eachBlock = [&](int count, auto sampleOf, auto done) {
        const int group = std::max(1, kPackets / count), atOnce = std::min(count, kPackets);
        eachTile([&](int x0, int y0, int x1, int y1) {
            const int across = (x1 - x0 + kBlock - 1) / kBlock;
            const int blocks = across * ((y1 - y0 + kBlock - 1) / kBlock);
            for (int b0 = 0; b0 < blocks; b0 += group) {
                // The group's blocks: block i's pixel p at (x[i] + p % w[i], y[i] + p / w[i]), its
                // sums at first[i] + p.
                const int g = std::min(group, blocks - b0);
                int x[kPackets], y[kPackets], w[kPackets], n[kPackets], first[kPackets + 1] = {};
                for (int i = 0; i < g; ++i) {
                    x[i] = x0 + (b0 + i) % across * kBlock, y[i] = y0 + (b0 + i) / across * kBlock;
                    w[i] = std::min(x1 - x[i], kBlock), n[i] = w[i] * std::min(y1 - y[i], kBlock);
                    first[i + 1] = first[i] + n[i];
                }
                Vec3 sums[kBatch];
                int hits[kBatch] = {};
                std::fill(sums, sums + first[g], Vec3(0.0));
                // Each of the group's blocks and each sample k0 + j: its rays in turn.
                auto eachRay = [&](int k0, int samples, auto visit) {
                    for (int i = 0, r = 0; i < g; ++i)
                        for (int j = 0; j < samples; ++j)
                            for (int p = 0; p < n[i]; ++p, ++r)
                                visit(r, first[i] + p, x[i] + p % w[i], y[i] + p / w[i], k0 + j);
                };
                for (int k0 = 0; k0 < count; k0 += atOnce) {
                    const int samples = std::min(count - k0, atOnce), m = samples * first[g];
                    BatchArray<Ray> rays(m);
                    BatchArray<Hit> found(m);
                    bool any[kBatch];
                    eachRay(k0, samples, [&](int r, int, int px, int py, int k) {
                        rays[r] = cameraRay(px, py, sampleOf(px, py, k), spp);
                    });
                    scene.intersectPacket(rays, found, any, m);
                    Vec3 colors[kBatch];
                    bool hit[kBatch];
                    BatchArray<SampleSeen> seen(sampleDone ? m : 0);
                    tracer.traced(rays, found, any, m, 0, true, kWholeWeights.data(), colors, hit,
                                  sampleDone ? static_cast<SampleSeen*>(seen) : nullptr);
                    eachRay(k0, samples, [&](int r, int pixel, int px, int py, int k) {
                        sums[pixel] += colors[r];
                        hits[pixel] += hit[r];
                        if (sampleDone)
                            (*sampleDone)(px, py, sampleOf(px, py, k), rays[r], colors[r], seen[r]);
                    });
                }
                for (int i = 0; i < g; ++i)
                    for (int p = 0; p < n[i]; ++p)
                        done(x[i] + p % w[i], y[i] + p / w[i], sums[first[i] + p], hits[first[i] + p]);
            }
        });
    };

    if (!adaptive) {
        eachBlock(
            spp, [](int, int, int k) { return k; },
            [&](int x, int y, const Vec3& sum, int hits) {
                if (!sampleDone) store(x, y, sum, hits, spp);
            });
    } else {
        // One of each pixel's stratified samples first, then the others where the image has an
        // edge: the first is kept, so an edge pixel costs spp rays in all, as without adaptivity,
        // and is summed in the same order, so it equals the uniform render's pixel (but where a
        // packet's walk, render/PacketWalk.h, moved where a march samples by a rounding).
        auto firstSample = [&](int x, int y) { return int(jitter(x, y, 0, 2) * spp); };
        std::vector<Vec3> firstColor(std::size_t(width) * height, Vec3(0.0));
        eachBlock(
            1, [&](int x, int y, int) { return firstSample(x, y); },
            [&](int x, int y, const Vec3& sum, int hits) {
                firstColor[std::size_t(y) * width + x] = sum;
                store(x, y, sum, hits, 1);
            });
        if (control && control->mergeFirstPass) control->mergeFirstPass(image, &firstColor[0][0]);
        const Image first = image;
        auto contrast = [&](int x, int y, int nx, int ny) {
            if (nx < 0 || ny < 0 || nx >= width || ny >= height) return 0.0f;
            const float *a = first.pixel(x, y), *b = first.pixel(nx, ny);
            return std::abs(a[0] - b[0]) + std::abs(a[1] - b[1]) + std::abs(a[2] - b[2]);
        };
        const float threshold = static_cast<float>(scene.image.adaptive);
        eachTile([&](int x0, int y0, int x1, int y1) {
            // The tile's edge pixels, back and forth so that each follows a neighbour (the
            // projections take the previous ray's extreme as a floor for the next one's), and
            // their other samples' camera rays traced kBatch at a time.
            std::vector<openvdb::Coord> edges;
            for (int y = y0; y < y1; ++y)
                for (int i = 0; i < x1 - x0; ++i) {
                    const int x = (y - y0) % 2 == 0 ? x0 + i : x1 - 1 - i;
                    if (std::max({contrast(x, y, x - 1, y), contrast(x, y, x + 1, y),
                                  contrast(x, y, x, y - 1), contrast(x, y, x, y + 1)}) > threshold)
                        edges.emplace_back(x, y, 0);
                }
            std::vector<Vec3> colors(edges.size() * spp);
            std::vector<char> hitSomething(edges.size() * spp);
            Ray rays[kBatch];
            std::size_t slot[kBatch];
            int n = 0;
            auto trace = [&] {
                Vec3 color[kBatch];
                bool hit[kBatch];
                tracer.trace(rays, n, 0, true, kWholeWeights.data(), color, hit);
                for (int r = 0; r < n; ++r) colors[slot[r]] = color[r], hitSomething[slot[r]] = hit[r];
                n = 0;
            };
            for (std::size_t e = 0; e < edges.size(); ++e)
                for (int s = 0; s < spp; ++s) {
                    if (s == firstSample(edges[e].x(), edges[e].y())) continue;
                    rays[n] = cameraRay(edges[e].x(), edges[e].y(), s, spp), slot[n++] = e * spp + s;
                    if (n == kBatch) trace();
                }
            if (n > 0) trace();
            for (std::size_t e = 0; e < edges.size(); ++e) {
                const int x = edges[e].x(), y = edges[e].y(), kept = firstSample(x, y);
                const std::size_t i = std::size_t(y) * width + x;
                Vec3 sum(0.0);
                int hits = 0;
                for (int s = 0; s < spp; ++s) {
                    if (s != kept)
                        sum += colors[e * spp + s], hits += hitSomething[e * spp + s];
                    else
                        sum += firstColor[i], hits += first.alpha[i] > 0.5f;
                }
                store(x, y, sum, hits, spp);
            }
        });
    }
    progress.finish();
    return image;
}

}  // namespace volt
