#include "render/Renderer.h"

#include "volume/Progress.h"

#include <tbb/blocked_range2d.h>
#include <tbb/parallel_for.h>
#include <xmmintrin.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>

namespace volt {
namespace {

constexpr int kTile = 16;

// A few ulps of the scene's size, to start secondary rays off the surface they leave.
double sceneEpsilon(const Scene& scene) {
    openvdb::BBoxd box;
    for (const auto& o : scene.objects) box.expand(o->boundsWS());
    return 1e-5 * std::max(1.0, box.extents().length());
}

double lightFraction(const Scene& scene, const Object& receiver, const Vec3& p, const Vec3& toLight,
                     double distance, double eps) {
    if (!receiver.effects.receiveShadows) return 1.0;
    Ray shadow{p, toLight, eps, distance - eps};
    Hit blocker;
    return scene.intersect(shadow, blocker, [](const Object& o) { return o.effects.castShadows; }) ? 0.0 : 1.0;
}

Vec3 shade(const Scene& scene, const Ray& ray, Hit& hit, double eps) {
    const Object& object = *hit.object;
    object.surface(ray, hit);
    const Material& m = object.material;
    Vec3 n = hit.normalWS;
    if (n.dot(ray.dir) > 0.0) n = -n;  // light the side the ray sees
    const Vec3 p = hit.pointWS + n * eps;

    Vec3 result = scene.render.ambient * m.ambientCoefficient() * hit.color;
    for (const LightDesc& light : scene.lights) {
        Vec3 toLight;
        double distance, attenuation = 1.0;
        if (light.type == LightDesc::Type::Point) {
            toLight = light.position - p;
            distance = toLight.length();
            if (distance == 0.0) continue;
            toLight /= distance;
            const Vec3& k = light.attenuation;
            attenuation = 1.0 / (k[0] + k[1] * distance + k[2] * distance * distance);
        } else {
            toLight = -light.direction;
            distance = std::numeric_limits<double>::infinity();
        }
        const double nl = n.dot(toLight);
        if (nl <= 0.0) continue;
        const double s = lightFraction(scene, object, p, toLight, distance, eps);
        if (s == 0.0) continue;
        const Vec3 h = (toLight - ray.dir).unitSafe();
        const double spec = m.specular > 0.0 ? m.specular * std::pow(std::max(0.0, n.dot(h)), m.shininess) : 0.0;
        result += light.color * (light.intensity * attenuation * s) * (hit.color * (m.diffuse * nl) + Vec3(spec));
    }
    return result;
}

// Sample positions within a pixel: jittered strata on a square grid when the count is a square,
// otherwise n-rooks (one sample in each row and each column of an n x n grid).
class PixelSampler {
public:
    explicit PixelSampler(int n) : n_(n), side_(static_cast<int>(std::lround(std::sqrt(double(n))))) {
        if (side_ * side_ != n) side_ = 0;
        step_ = std::max(1, static_cast<int>(n * 0.618));
        while (std::gcd(step_, n) != 1) ++step_;
    }
    template <typename Jitter>
    void position(int s, Jitter jit, double& sx, double& sy) const {
        if (n_ == 1) sx = sy = 0.5;
        else if (side_) sx = ((s % side_) + jit(0)) / side_, sy = ((s / side_) + jit(1)) / side_;
        else sx = ((s * step_) % n_ + jit(0)) / n_, sy = (s + jit(1)) / n_;
    }

private:
    int n_, side_, step_;
};

// Per-pixel jitter from a hash, so that images do not depend on the thread schedule.
double jitter(std::uint32_t x, std::uint32_t y, std::uint32_t s, std::uint32_t axis) {
    std::uint32_t h = x * 0x8da6b343u ^ y * 0xd8163841u ^ s * 0xcb1ab31fu ^ axis * 0x165667b1u;
    h ^= h >> 16, h *= 0x7feb352du, h ^= h >> 15, h *= 0x846ca68bu, h ^= h >> 16;
    return (h >> 8) * (1.0 / 16777216.0);
}

}  // namespace

Image render(const Scene& scene) {
    const int width = scene.image.width, height = scene.image.height, spp = scene.image.samples;
    const PixelSampler sampler(spp);
    const double eps = sceneEpsilon(scene);
    Image image(width, height);
    const int tilesX = (width + kTile - 1) / kTile, tilesY = (height + kTile - 1) / kTile;
    Progress progress("render", std::uint64_t(tilesX) * tilesY);

    tbb::parallel_for(tbb::blocked_range2d<int>(0, tilesY, 1, 0, tilesX, 1), [&](const tbb::blocked_range2d<int>& r) {
        _MM_SET_FLUSH_ZERO_MODE(_MM_FLUSH_ZERO_ON);
        for (int ty = r.rows().begin(); ty != r.rows().end(); ++ty)
            for (int tx = r.cols().begin(); tx != r.cols().end(); ++tx) {
                for (int y = ty * kTile; y < std::min(height, (ty + 1) * kTile); ++y)
                    for (int x = tx * kTile; x < std::min(width, (tx + 1) * kTile); ++x) {
                        Vec3 sum(0.0);
                        int hits = 0;
                        for (int s = 0; s < spp; ++s) {
                            double sx, sy;
                            sampler.position(s, [&](int axis) { return jitter(x, y, s, axis); }, sx, sy);
                            const Ray ray = scene.camera.generate(x + sx, y + sy);
                            Hit hit;
                            if (scene.intersect(ray, hit)) {
                                sum += shade(scene, ray, hit, eps);
                                ++hits;
                            } else {
                                sum += scene.render.background;
                            }
                        }
                        float* px = image.pixel(x, y);
                        for (int c = 0; c < 3; ++c) px[c] = static_cast<float>(sum[c] / spp);
                        image.alpha[std::size_t(y) * width + x] = float(hits) / spp;
                    }
                progress.advance();
            }
    });
    progress.finish();
    return image;
}

}  // namespace volt
