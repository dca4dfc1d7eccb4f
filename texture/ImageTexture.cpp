#include "texture/ImageTexture.h"

#include "util/ColorSpace.h"
#include "util/ImageFiles.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace volt {

using openvdb::Vec3d;

Projection2D projection2DFromString(const std::string& name) {
    if (name == "planar") return Projection2D::Planar;
    if (name == "cylindrical") return Projection2D::Cylindrical;
    if (name == "spherical") return Projection2D::Spherical;
    throw std::invalid_argument("unknown projection '" + name + "' (planar, cylindrical or spherical)");
}

namespace {

class ImageTexture final : public SolidTexture {
public:
    ImageTexture(const DecodedImage& image, const ImageProjection& projection)
        : width_(image.width), height_(image.height), projection_(projection) {
        axis_ = projection.axis / projection.axis.length();
        const Vec3d x = std::abs(axis_[0]) > 0.999 ? Vec3d(0, 1, 0) : Vec3d(1, 0, 0);
        e1_ = x - axis_ * x.dot(axis_);
        e1_.normalize();
        e2_ = axis_.cross(e1_);
        // Linear RGB, row 0 at the bottom so that v grows upward.
        rgb_.resize(std::size_t(width_) * height_);
        for (int y = 0; y < height_; ++y)
            for (int x = 0; x < width_; ++x) {
                const float* px = &image.pixels[(std::size_t(height_ - 1 - y) * width_ + x) * image.channels];
                Vec3d c;
                for (int k = 0; k < 3; ++k) {
                    const float v = px[std::min(k, image.channels - 1)];
                    c[k] = image.integer ? srgbToLinear(v) : v;
                }
                rgb_[std::size_t(y) * width_ + x] = c;
            }
    }

    Vec3d color(const Vec3d& p, double) const override {
        const Vec3d r = p - projection_.origin;
        double u = 0.0, v = 0.0;
        const double a = r.dot(axis_), angle = std::atan2(r.dot(e2_), r.dot(e1_)) / (2.0 * M_PI);
        switch (projection_.kind) {
        case Projection2D::Planar:
            u = r.dot(e1_) / projection_.width, v = r.dot(e2_) / projection_.height;
            break;
        case Projection2D::Cylindrical: u = angle, v = a / projection_.height; break;
        case Projection2D::Spherical: {
            const double len = r.length();
            u = angle, v = len > 0.0 ? std::asin(std::clamp(a / len, -1.0, 1.0)) / M_PI + 0.5 : 0.5;
            break;
        }
        }
        return bilinear(u * width_ - 0.5, v * height_ - 0.5);
    }

private:
    // Pixel (i, j) has its center at (i, j); the picture repeats.
    Vec3d bilinear(double x, double y) const {
        const double fx = std::floor(x), fy = std::floor(y), tx = x - fx, ty = y - fy;
        auto at = [&](double i, double j) {
            const long long w = width_, h = height_;
            const long long ii = ((static_cast<long long>(i) % w) + w) % w,
                            jj = ((static_cast<long long>(j) % h) + h) % h;
            return rgb_[std::size_t(jj) * width_ + std::size_t(ii)];
        };
        return (at(fx, fy) * (1 - tx) + at(fx + 1, fy) * tx) * (1 - ty) +
               (at(fx, fy + 1) * (1 - tx) + at(fx + 1, fy + 1) * tx) * ty;
    }

    int width_, height_;
    ImageProjection projection_;
    Vec3d axis_, e1_, e2_;
    std::vector<Vec3d> rgb_;
};

}  // namespace

SolidTexturePtr imageTexture(const std::filesystem::path& path, const ImageProjection& projection) {
    const DecodedImage image = readImage(path);
    if (image.width <= 0 || image.height <= 0 || image.channels <= 0)
        throw std::runtime_error(path.string() + ": an empty image");
    return std::make_shared<const ImageTexture>(image, projection);
}

}  // namespace volt
