// Google Benchmark of the core steps: volume-sampling a sphere and a .csg loop of many parts, ray tracing its
// isosurface, and projecting the MRI head of Debian's mricron-data (181 x 217 x 181) by maximum value and by
// compositing. Run with `make bench`.
#include "csg/CsgVolume.h"
#include "render/BrickField.h"
#include "render/Isosurface.h"
#include "render/Compositing.h"
#include "render/ExtremeProjection.h"
#include "render/Renderer.h"
#include "volume/ScanImport.h"
#include "volume/VolumeFile.h"
#include "voxelize/Primitives.h"
#include "voxelize/SampleShape.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <string>

namespace {

// Renders of one scene, timed: the field builds a brick's record when a ray first reaches it, so
// an untimed render first builds what the rays reach (what the field's construction did before
// records were built on first use), and the loop times rendering alone.
void timeRenders(benchmark::State& state, const volt::Scene& scene) {
    benchmark::DoNotOptimize(volt::render(scene));
    for (auto _ : state) benchmark::DoNotOptimize(volt::render(scene));
}

void BM_SampleSphere(benchmark::State& state) {
    volt::initializeOpenVDB();
    volt::SampleSettings s;
    const double radius = double(state.range(0));
    for (auto _ : state) benchmark::DoNotOptimize(volt::sampleShape(volt::Sphere(radius), s));
    state.SetItemsProcessed(state.iterations() * int64_t(4.0 * M_PI * radius * radius));  // surface voxels
}
BENCHMARK(BM_SampleSphere)->Arg(20)->Arg(100)->Unit(benchmark::kMillisecond);

// A .csg loop of N iterations, a ball each (radius 4 voxels, 12 apart on a square grid), from text
// to volume: the cost should grow with N (the balls' band voxels), not with N^2.
void BM_CsgLoop(benchmark::State& state) {
    volt::initializeOpenVDB();
    const std::string n = std::to_string(state.range(0));
    const std::string side = std::to_string(static_cast<int>(std::sqrt(double(state.range(0)))));
    const volt::lang::Source src =
        volt::lang::inlineSource("voxel_size = 0.25\nunion(for i in range(" + n + "): translate([i % " +
                                 side + " * 3, floor(i / " + side + ") * 3, 0], sphere(1)))");
    for (auto _ : state) benchmark::DoNotOptimize(volt::csg::buildVolume(src));
    state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_CsgLoop)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_RenderSphereIsosurface(benchmark::State& state) {
    volt::initializeOpenVDB();
    const volt::Volume v = volt::csg::buildVolume(volt::lang::inlineSource("sphere(radius=100)"));
    volt::CameraDesc cam;
    cam.eye = {0, 0, -400};
    cam.fovDegrees = 35;
    const int size = int(state.range(0));
    volt::Scene scene{{size, size, 1}, {}, volt::Camera(cam, size, size), {volt::Light{}}, {}, {}, {}, {}, {}, {}};
    auto field = std::make_shared<const volt::BrickField>(v.density, std::size_t(1) << 32);
    scene.add(std::make_unique<volt::Isosurface>(field, volt::Affine::fromTransform(v.transform()),
                                                 volt::IsosurfaceSettings{}));
    timeRenders(state, scene);
    state.SetItemsProcessed(state.iterations() * size * size);  // camera rays
}
BENCHMARK(BM_RenderSphereIsosurface)->Arg(512)->Unit(benchmark::kMillisecond)->UseRealTime();

// 512x512 rays through the whole head, from the side; arg 0: maximum (trilinear), 1: composite
// with gradient shading, 2: maximum (nearest).
void BM_ProjectHead(benchmark::State& state) {
    const char* path = "/usr/share/mricron/templates/ch2.nii.gz";
    if (!std::filesystem::exists(path)) return state.SkipWithError("needs mricron-data");
    volt::initializeOpenVDB();
    const volt::Volume head = volt::importScan(path, {});
    volt::CameraDesc cam;
    cam.eye = {400, 0, 0};
    cam.lookAt = {0, -18, 18};
    cam.fovDegrees = 35;
    volt::Scene scene{{512, 512, 1}, {}, volt::Camera(cam, 512, 512), {volt::Light{}}, {}, {}, {}, {}, {}, {}};
    const bool composite = state.range(0) == 1;
    const volt::Interpolation interpolation =
        state.range(0) == 2 ? volt::Interpolation::Nearest : volt::Interpolation::Trilinear;
    auto field = std::make_shared<volt::BrickField>(head.density, std::size_t(1) << 32);
    const volt::Affine worldFromIndex = volt::Affine::fromTransform(head.transform());
    if (composite) {
        field->buildGradients(std::size_t(1) << 32);  // as the scene does for shaded compositing
        volt::CompositeSettings c;
        c.shaded = true;
        c.interpolation = interpolation;
        c.transfer = volt::TransferFunction({{0, {0, 0, 0}, 0},
                                             {60, {0.9, 0.7, 0.6}, 0.02},
                                             {120, {1, 0.9, 0.8}, 0.3},
                                             {254, {1, 1, 1}, 0.6}});
        scene.add(std::make_unique<volt::Compositing>(field, worldFromIndex, c));
    } else {
        scene.add(std::make_unique<volt::ExtremeProjection>(
            field, worldFromIndex, volt::ExtremeProjection::Extreme::Maximum, interpolation,
            volt::TransferFunction::ramp(0, 254, 1.0)));
    }
    timeRenders(state, scene);
    state.SetItemsProcessed(state.iterations() * 512 * 512);  // camera rays
}
BENCHMARK(BM_ProjectHead)->Arg(0)->Arg(2)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

// A sparse volume: a sphere's shell 3 voxels thick, of radius 300 or 700 voxels, empty inside and
// out, so that rays cross long runs of empty macrocells (render/MacrocellWalk.h chooses its walk
// by their count); the maximum (trilinear) at 512x512.
void BM_ProjectShell(benchmark::State& state) {
    volt::initializeOpenVDB();
    const std::string r = std::to_string(state.range(0)), inner = std::to_string(state.range(0) - 3);
    const volt::Volume v = volt::csg::buildVolume(
        volt::lang::inlineSource("difference(sphere(radius=" + r + "), sphere(radius=" + inner + "))"));
    volt::CameraDesc cam;
    cam.eye = {0, 0, -3.3 * double(state.range(0))};
    cam.fovDegrees = 40;
    volt::Scene scene{{512, 512, 1}, {}, volt::Camera(cam, 512, 512), {volt::Light{}}, {}, {}, {}, {}, {}, {}};
    auto field = std::make_shared<const volt::BrickField>(v.density, std::size_t(1) << 32);
    scene.add(std::make_unique<volt::ExtremeProjection>(
        field, volt::Affine::fromTransform(v.transform()), volt::ExtremeProjection::Extreme::Maximum,
        volt::Interpolation::Trilinear, volt::TransferFunction::ramp(0, 1, 1.0)));
    timeRenders(state, scene);
    state.SetItemsProcessed(state.iterations() * 512 * 512);  // camera rays
}
BENCHMARK(BM_ProjectShell)->Arg(300)->Arg(700)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
