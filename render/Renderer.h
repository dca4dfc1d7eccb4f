#pragma once
// The ray tracer's main loop: image tiles in parallel (oneTBB, dynamic scheduling), samples per
// pixel on a jittered rotated grid (render/PixelSampler.h), and the surface illumination of
// Eq. 2 of the paper (Sobierajski and Kaufman 1994): ambient, diffuse and Blinn specular terms from every
// light, with distance attenuation and shadows.
//
//   volt::Image image = volt::render(scene);
//
// An interactive view watches the tiles as they finish and stops a render that a newer view
// has made stale (navigator/):
//
//   volt::RenderControl control;
//   control.tileDone = [&](const volt::Image& image, const volt::TileRect& r) { send(image, r); };
//   control.cancelled = [&] { return generation != mine; };
//   volt::render(scene, "", &control);

#include "render/Image.h"
#include "render/Scene.h"

#include <functional>
#include <string>

namespace volt {

struct TileRect {
    int x0, y0, x1, y1;  ///< pixels [x0, x1) x [y0, y1)
};

/// What a camera sample saw besides its color, for putting together the parts of its ray that
/// several processes rendered (render/Bricks.h).
struct SampleSeen {
    double through = 1.0;  ///< the fraction of the background that shows (0 where a surface was hit)
    double key = 0.0;      ///< a lone point projection's VolumeSegment::key
};

struct RenderControl {
    /// Called on a worker thread when a tile's pixels are final (with `adaptive`, once after
    /// each pass); only that tile of the image may be read until the call returns.
    std::function<void(const Image& image, const TileRect& tile)> tileDone;
    /// Asked before each tile: true skips the rest, and the image returned is incomplete.
    std::function<bool()> cancelled;

    // Tiles dealt out across processes (api/Distributed.h): each renders the tiles it is given.
    /// Pixels per tile edge; 0: renderTileSize(width, height, this process's threads).
    int tileSize = 0;
    /// When set, the tiles to render: the next tile's index (row by row, x fastest) into `tile`,
    /// false when none are left for this pass. Called from the worker threads.
    std::function<bool(int& tile)> nextTile;
    /// With nextTile and `adaptive`, between the two passes: every process's first-pass pixels
    /// merged into `image` and `firstColors` (3 doubles a pixel, the first sample's color),
    /// zeros where this process rendered nothing; and nextTile made to deal the tiles again.
    std::function<void(Image& image, double* firstColors)> mergeFirstPass;

    // A volume's bricks across processes (api/Distributed.h): each renders its part of every ray.
    /// When set, cuts each camera ray (tMin, tMax) to the part this process renders.
    std::function<void(Ray& ray)> cutCameraRay;
    /// When set (and the image not `adaptive`), called with each camera sample (s: its number in
    /// the pixel): its ray, its color (the background included, as much as shows) and what it
    /// saw; the pixels are not kept then (render() returns an empty image; tileDone sees it).
    std::function<void(int x, int y, int s, const Ray& ray, const Vec3& color, const SampleSeen& seen)> sampleDone;
};

/// The tiles' edge in pixels for a width x height image rendered on `threads` threads: 16, or
/// less where the image would have fewer than 4 tiles a thread.
int renderTileSize(int width, int height, int threads);

/// `progress` labels the progress shown on a terminal ("frame 3 of 60"); empty shows none.
Image render(const Scene& scene, const std::string& progress = "render",
             const RenderControl* control = nullptr);

}  // namespace volt
