#pragma once
// The sRGB transfer curve: Volt computes in linear RGB; 8- and 16-bit images and colors stored
// as bytes are sRGB-encoded.

#include <algorithm>
#include <cmath>

namespace volt {

inline float srgbToLinear(float c) {
    return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}

inline float linearToSrgb(float linear) {
    const float c = std::clamp(linear, 0.0f, 1.0f);
    return c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
}

}  // namespace volt
