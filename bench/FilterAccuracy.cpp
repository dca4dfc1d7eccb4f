// Measures the surface accuracy of every filter and radius on a sphere of radius 20 voxels:
// the figures behind the default filter (voxelize/Filter.h). Prints a Markdown table.
#include "support/SurfaceError.h"
#include "volume/VolumeFile.h"
#include "voxelize/Primitives.h"
#include "voxelize/SampleShape.h"

#include <cstdio>

int main() {
    volt::initializeOpenVDB();
    const auto points = volt::test::spherePoints(20.0, 2000);
    std::printf(
        "| filter | radius (voxels) | RMS error (voxels) | max error (voxels) | mean normal error (deg) | "
        "max normal error (deg) |\n");
    std::printf("|---|---|---|---|---|---|\n");
    for (volt::FilterKind kind : {volt::FilterKind::Box, volt::FilterKind::Tent, volt::FilterKind::Gaussian})
        for (double radius : {1.0, 1.5, 2.0, 2.5, 3.0, 4.0}) {
            volt::SampleSettings s;
            s.filter = {kind, radius};
            const volt::Volume v = volt::sampleShape(volt::Sphere(20.0), s);
            const auto e = volt::test::measureSurfaceError(*v.density, points);
            std::printf("| %s | %.1f | %.4f | %.4f | %.3f | %.3f |\n", s.filter.name().c_str(), radius,
                        e.rmsVoxels, e.maxVoxels, e.meanAngleDeg, e.maxAngleDeg);
        }
}
