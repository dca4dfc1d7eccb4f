#pragma once
// Perspective and orthographic cameras. Raster coordinates: x right, y down, pixel (i, j)
// covers [i, i+1] x [j, j+1]; the world is right-handed.

#include "render/Ray.h"
#include "render/SceneDesc.h"

namespace volt {

class Camera {
public:
    Camera(const CameraDesc& desc, int width, int height);
    Ray generate(double rasterX, double rasterY) const;

private:
    CameraDesc::Type type_;
    Vec3 eye_, forward_, right_, up_;
    double halfHeight_, halfWidth_;  ///< of the image plane at distance 1 (perspective) or in world units
    int width_, height_;
};

}  // namespace volt
