#include "fuzz/Fixtures.h"

#include "csg/CsgVolume.h"
#include "fuzz/FuzzTarget.h"
#include "util/ImageFiles.h"
#include "volume/VolumeFile.h"

#include <limits>
#include <vector>

namespace volt::fuzz {

const Volume& smallSphere() {
    static const Volume sphere = csg::buildVolume(lang::inlineSource("color([1, 0.5, 0.2], sphere(4))"));
    return sphere;
}

void writeFixtures() {
    static const bool done = [] {
        writeVolume(smallSphere(), scratch() / "sphere.vdb");
        Volume broken = smallSphere();
        broken.density = broken.density->deepCopy();
        broken.color = broken.color->deepCopy();
        broken.density->tree().setValue(openvdb::Coord(0, 0, 4), std::numeric_limits<float>::quiet_NaN());
        broken.density->tree().setValue(openvdb::Coord(0, 4, 0), -std::numeric_limits<float>::infinity());
        broken.color->tree().setValue(openvdb::Coord(4, 0, 0),
                                      openvdb::Vec3s(std::numeric_limits<float>::quiet_NaN()));
        writeVolume(broken, scratch() / "nonfinite.vdb");
        writeInput("cube.obj",
                   "v -4 -4 -4\nv 4 -4 -4\nv 4 4 -4\nv -4 4 -4\nv -4 -4 4\nv 4 -4 4\nv 4 4 4\nv -4 4 4\n"
                   "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 3 4 8 7\nf 2 3 7 6\nf 1 5 8 4\n");
        writeInput("ramp.tf", "0 0 0 0 0\n0.5 1 0.5 0 0.5\n1 1 1 1 1\n");
        std::vector<float> pixels(8 * 8 * 3);
        for (int i = 0; i < 64; ++i)
            for (int c = 0; c < 3; ++c) pixels[i * 3 + c] = ((i % 8) + (i / 8)) % 2 ? 1.0f : 0.2f * c;
        writeImage(scratch() / "checker.png", "checker.png", 8, 8, 3, pixels.data(), false);
        return true;
    }();
    (void)done;
}

}  // namespace volt::fuzz
