#pragma once
// Several volumes seen along one ray, mixed in depth order (the paper's Eq. 3, and Eq. 4 for
// shadow rays): each maximum, minimum or average is a point at the depth of its value; each
// composited volume a stretch of samples. Where composited volumes overlap, their samples are
// taken together at each step - extinctions add, colors weigh by extinction - so that two
// interpenetrating clouds look as one, not as one painted over the other.
//
//   const VolumeSegment seen = mixVolumes(volumes, ray, hit.t, scene.lights, scene.render.ambient);
//   color = seen.color + behind * (1 - seen.alpha);

#include "render/SeenVolume.h"

#include <span>

namespace volt {

VolumeSegment mixVolumes(std::span<const SeenVolume* const> volumes, const Ray& ray, double tEnd,
                         const std::vector<Light>& lights, const Vec3& ambient);

}  // namespace volt
