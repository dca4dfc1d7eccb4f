#include "texture/Procedural.h"

#include "texture/Noise.h"
#include "util/InputChecks.h"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <stdexcept>
#include <utility>

namespace volt {

using openvdb::Vec3d;

openvdb::Vec3d ColorRamp::at(double t) const {
    if (colors.size() == 1 || !(t > 0.0)) return colors.front();
    if (t >= 1.0) return colors.back();
    const double x = t * double(colors.size() - 1);
    const std::size_t i = static_cast<std::size_t>(x);
    const double f = x - double(i);
    return colors[i] * (1.0 - f) + colors[i + 1] * f;
}

namespace {

// A texture from a function of the point and the value.
template <typename F>
class FunctionTexture final : public SolidTexture {
public:
    FunctionTexture(F f, double evaluations) : f_(std::move(f)), evaluations_(evaluations) {}
    Vec3d color(const Vec3d& p, double value) const override { return f_(p, value); }
    double evaluations() const override { return evaluations_; }

private:
    F f_;
    double evaluations_;
};

// A texture; a composed one names the textures it evaluates.
template <typename F>
SolidTexturePtr make(F f, std::initializer_list<const SolidTexture*> operands = {}) {
    double evaluations = 1.0;
    for (const SolidTexture* t : operands) evaluations += t->evaluations();
    if (evaluations > SolidTexture::kMostEvaluations)
        throw std::invalid_argument("the texture would evaluate " + shortNumber(evaluations) +
                                    " textures at every point, more than " +
                                    shortNumber(SolidTexture::kMostEvaluations) +
                                    " (a texture used twice counts twice)");
    return std::make_shared<const FunctionTexture<F>>(std::move(f), evaluations);
}

// Colors cycled by an integer, negative ones too.
const Vec3d& cycle(const ColorRamp& r, long long k) {
    const long long n = static_cast<long long>(r.colors.size());
    return r.colors[static_cast<std::size_t>(((k % n) + n) % n)];
}

Vec3d unit(const Vec3d& d) { return d / d.length(); }

}  // namespace

SolidTexturePtr checkerTexture(double size, ColorRamp colors) {
    return make([size, colors = std::move(colors)](const Vec3d& p, double) {
        const auto cell = [&](int i) { return static_cast<long long>(std::floor(p[i] / size)); };
        return cycle(colors, cell(0) + cell(1) + cell(2));
    });
}

SolidTexturePtr bandsTexture(double width, const Vec3d& direction, ColorRamp colors) {
    return make([width, d = unit(direction), colors = std::move(colors)](const Vec3d& p, double) {
        return cycle(colors, static_cast<long long>(std::floor(p.dot(d) / width)));
    });
}

SolidTexturePtr noiseTexture(double scale, std::uint64_t seed, ColorRamp ramp) {
    return make([scale, noise = PerlinNoise(seed), ramp = std::move(ramp)](const Vec3d& p, double) {
        return ramp.at(0.5 + 0.5 * noise(p / scale));
    });
}

SolidTexturePtr turbulenceTexture(double scale, int octaves, std::uint64_t seed, ColorRamp ramp) {
    return make([scale, octaves, noise = PerlinNoise(seed), ramp = std::move(ramp)](const Vec3d& p, double) {
        return ramp.at(noise.turbulence(p / scale, octaves));
    });
}

SolidTexturePtr marbleTexture(double scale, const Vec3d& direction, double turbulence, int octaves,
                              std::uint64_t seed, ColorRamp ramp) {
    return make([=, d = unit(direction), noise = PerlinNoise(seed), ramp = std::move(ramp)](const Vec3d& p,
                                                                                            double) {
        const Vec3d q = p / scale;
        return ramp.at(0.5 +
                       0.5 * std::sin(2.0 * M_PI * (q.dot(d) + turbulence * noise.turbulence(q, octaves))));
    });
}

SolidTexturePtr woodTexture(double scale, const Vec3d& axis, const Vec3d& center, double turbulence,
                            std::uint64_t seed, ColorRamp ramp) {
    return make(
        [=, a = unit(axis), noise = PerlinNoise(seed), ramp = std::move(ramp)](const Vec3d& p, double) {
            const Vec3d r = p - center;
            const double ring = (r - a * r.dot(a)).length() / scale + turbulence * noise(p / scale);
            return ramp.at(0.5 - 0.5 * std::cos(2.0 * M_PI * ring));  // smooth: no seam between rings
        });
}

SolidTexturePtr graniteTexture(double scale, std::uint64_t seed, ColorRamp ramp) {
    return make([scale, noise = PerlinNoise(seed), ramp = std::move(ramp)](const Vec3d& p, double) {
        return ramp.at(std::min(1.0, 1.5 * noise.turbulence(p * (4.0 / scale), 5)));
    });
}

SolidTexturePtr valueTexture(double low, double high, ColorRamp ramp) {
    return make([low, high, ramp = std::move(ramp)](const Vec3d&, double value) {
        return ramp.at((value - low) / (high - low));
    });
}

SolidTexturePtr constantTexture(const Vec3d& rgb) {
    return make([rgb](const Vec3d&, double) { return rgb; });
}

SolidTexturePtr mixTexture(SolidTexturePtr a, SolidTexturePtr b, SolidTexturePtr by) {
    const std::initializer_list<const SolidTexture*> operands = {a.get(), b.get(), by.get()};
    return make(
        [a = std::move(a), b = std::move(b), by = std::move(by)](const Vec3d& p, double value) {
            const Vec3d m = by->color(p, value);
            const double t = std::clamp(0.2126 * m[0] + 0.7152 * m[1] + 0.0722 * m[2], 0.0, 1.0);
            return a->color(p, value) * (1.0 - t) + b->color(p, value) * t;
        },
        operands);
}

SolidTexturePtr transformedTexture(const Affine& m, SolidTexturePtr t) {
    const SolidTexture* operand = t.get();
    return make([inverse = m.inverse(), t = std::move(t)](const Vec3d& p,
                                                          double value) { return t->color(inverse.apply(p), value); },
                {operand});
}

}  // namespace volt
