// Google Benchmark of the steps of the first picture: volume-sampling a sphere and ray tracing
// its isosurface. Run with `make bench`.
#include "csg/CsgVolume.h"
#include "render/BrickField.h"
#include "render/Isosurface.h"
#include "render/Renderer.h"
#include "volume/VolumeFile.h"
#include "voxelize/SampleShape.h"
#include "voxelize/Primitives.h"

#include <benchmark/benchmark.h>

namespace {

void BM_SampleSphere(benchmark::State& state) {
    volt::initializeOpenVDB();
    volt::SampleSettings s;
    const double radius = double(state.range(0));
    for (auto _ : state) benchmark::DoNotOptimize(volt::sampleShape(volt::Sphere(radius), s));
    state.SetItemsProcessed(state.iterations() * int64_t(4.0 * M_PI * radius * radius));  // surface voxels
}
BENCHMARK(BM_SampleSphere)->Arg(20)->Arg(100)->Unit(benchmark::kMillisecond);

void BM_RenderSphereIsosurface(benchmark::State& state) {
    volt::initializeOpenVDB();
    const volt::Volume v = volt::csg::buildVolume(volt::csg::inlineSource("sphere(radius=100)"));
    volt::CameraDesc cam;
    cam.eye = {0, 0, -400};
    cam.fovDegrees = 35;
    const int size = int(state.range(0));
    volt::Scene scene{{size, size, 1}, {}, volt::Camera(cam, size, size), {volt::LightDesc{}}, {}, {}, {}, {}};
    auto field = std::make_shared<const volt::BrickField>(*v.density, std::size_t(1) << 32);
    scene.add(
        std::make_unique<volt::Isosurface>(field, volt::Affine::fromTransform(v.transform()), volt::IsosurfaceSettings{}));
    for (auto _ : state) benchmark::DoNotOptimize(volt::render(scene));
    state.SetItemsProcessed(state.iterations() * size * size);  // camera rays
}
BENCHMARK(BM_RenderSphereIsosurface)->Arg(512)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
