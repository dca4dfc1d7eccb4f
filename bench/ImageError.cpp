// volt_image_error IMAGE REFERENCE: how far an image is from a reference of the same size, in
// 8-bit sRGB levels: the RMS over all channels, and the share of pixels off by more than 8
// levels in some channel (visible aliasing or noise). For comparing antialiasing quality against
// a many-sample render of the same scene.

#include "util/ImageFiles.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>

int main(int argc, char** argv) {
    if (argc != 3) {
        std::fprintf(stderr, "usage: volt_image_error IMAGE REFERENCE\n");
        return 2;
    }
    try {
        const volt::DecodedImage a = volt::readImage(argv[1]), r = volt::readImage(argv[2]);
        if (a.width != r.width || a.height != r.height || a.channels < 3 || r.channels < 3) {
            std::fprintf(stderr, "volt_image_error: %s and %s differ in size or channels\n", argv[1],
                         argv[2]);
            return 1;
        }
        double sum = 0.0;
        std::size_t off = 0;
        const std::size_t pixels = std::size_t(a.width) * a.height;
        for (std::size_t p = 0; p < pixels; ++p) {
            double worst = 0.0;
            for (int c = 0; c < 3; ++c) {
                const double d = 255.0 * (a.pixels[p * a.channels + c] - r.pixels[p * r.channels + c]);
                sum += d * d;
                worst = std::max(worst, std::abs(d));
            }
            off += worst > 8.0;
        }
        std::printf("rms %.2f levels, %.2f%% of pixels off by more than 8\n", std::sqrt(sum / (3.0 * pixels)),
                    100.0 * off / pixels);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "volt_image_error: %s\n", e.what());
        return 1;
    }
}
