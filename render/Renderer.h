#pragma once
// The ray tracer's main loop: image tiles in parallel (oneTBB, dynamic scheduling), samples per
// pixel on a jittered rotated grid (render/PixelSampler.h), and the surface illumination of
// Eq. 2 of the paper (Sobierajski and Kaufman 1994): ambient, diffuse and Blinn specular terms from every
// light, with distance attenuation and shadows.
//
//   volt::Image image = volt::render(scene);

#include "render/Image.h"
#include "render/Scene.h"

#include <string>

namespace volt {

/// `progress` labels the progress shown on a terminal ("frame 3 of 60").
Image render(const Scene& scene, const std::string& progress = "render");

}  // namespace volt
