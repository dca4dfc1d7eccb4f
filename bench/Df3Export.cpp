// Writes a volume's density as a POV-Ray df3 file (16-bit, big-endian, x fastest) over its
// active box plus one voxel, and prints the scale and translation that put the df3's unit cube
// where the volume lies, after a bound on the gradient in the cube's coordinates (the largest
// step between neighbouring samples along each axis, times the axis's samples, a tenth more):
// "max_gradient G scale <sx, sy, sz> translate <tx, ty, tz>". For bench/compare-povray.sh.
// A level set phi is written as 0.5 - phi / (2 background), clamped to [0, 1]: a map linear in
// phi, so that its trilinear 0.5 isosurface is phi's zero isosurface.
// Usage: volt_df3 IN.vdb OUT.df3
#include "volume/VolumeFile.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>

int main(int argc, char** argv) {
    if (argc != 3) {
        std::cerr << "usage: volt_df3 IN.vdb OUT.df3\n";
        return 2;
    }
    try {
        const volt::Volume v = volt::readVolume(argv[1]);
        openvdb::CoordBBox box = v.density->evalActiveVoxelBoundingBox();
        box.expand(1);
        const openvdb::Coord dim = box.dim();
        std::ofstream out(argv[2], std::ios::binary);
        auto put16 = [&](unsigned x) { out.put(char(x >> 8)), out.put(char(x & 255)); };
        for (int a = 0; a < 3; ++a) put16(unsigned(dim[a]));
        const auto acc = v.density->getConstAccessor();
        const bool levelSet = v.kind == volt::VolumeKind::LevelSet;
        double step[3] = {0, 0, 0};
        auto sample = [&](const openvdb::Coord& p) {
            const float value = acc.getValue(p);
            return std::clamp(levelSet ? 0.5f - value / (2.0f * v.density->background()) : value, 0.0f, 1.0f);
        };
        for (int z = box.min()[2]; z <= box.max()[2]; ++z)
            for (int y = box.min()[1]; y <= box.max()[1]; ++y)
                for (int x = box.min()[0]; x <= box.max()[0]; ++x) {
                    const openvdb::Coord p(x, y, z);
                    const float d = sample(p);
                    for (int a = 0; a < 3; ++a) {
                        openvdb::Coord q = p;
                        q[a] += 1;
                        step[a] = std::max(step[a], double(std::abs(sample(q) - d)) * dim[a]);
                    }
                    put16(unsigned(d * 65535.0f + 0.5f));
                }
        if (!out) throw std::runtime_error(std::string(argv[2]) + ": cannot write");
        // With `interpolate 1` POV-Ray puts sample i at i / dim of the unit cube (trilinear between
        // i / dim and (i + 1) / dim), so the cube's corner is the first voxel's center.
        const openvdb::Vec3d h = v.transform().voxelSize();
        const openvdb::Vec3d lo = v.transform().indexToWorld(box.min().asVec3d());
        std::printf("max_gradient %.3f scale <%.6f, %.6f, %.6f> translate <%.6f, %.6f, %.6f>\n",
                    1.1 * std::sqrt(step[0] * step[0] + step[1] * step[1] + step[2] * step[2]), dim[0] * h[0],
                    dim[1] * h[1], dim[2] * h[2], lo[0], lo[1], lo[2]);
    } catch (const std::exception& e) {
        std::cerr << "volt_df3: " << e.what() << "\n";
        return 1;
    }
    return 0;
}
