// Writes a volume's density as a POV-Ray df3 file (16-bit, big-endian, x fastest) over its
// active box plus one voxel, and prints the scale and translation that put the df3's unit cube
// where the volume lies: "scale <sx, sy, sz> translate <tx, ty, tz>". For bench/compare-povray.sh.
// Usage: volt_df3 IN.vdb OUT.df3
#include "volume/VolumeFile.h"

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
        for (int z = box.min()[2]; z <= box.max()[2]; ++z)
            for (int y = box.min()[1]; y <= box.max()[1]; ++y)
                for (int x = box.min()[0]; x <= box.max()[0]; ++x) {
                    const float d = std::clamp(acc.getValue(openvdb::Coord(x, y, z)), 0.0f, 1.0f);
                    put16(unsigned(d * 65535.0f + 0.5f));
                }
        if (!out) throw std::runtime_error(std::string(argv[2]) + ": cannot write");
        // Voxel i's sample sits at the middle of the i-th of the unit cube's dim slices.
        const openvdb::Vec3d h = v.transform().voxelSize();
        const openvdb::Vec3d lo = v.transform().indexToWorld(box.min().asVec3d() - openvdb::Vec3d(0.5));
        std::printf("scale <%.6f, %.6f, %.6f> translate <%.6f, %.6f, %.6f>\n", dim[0] * h[0], dim[1] * h[1], dim[2] * h[2],
                    lo[0], lo[1], lo[2]);
    } catch (const std::exception& e) {
        std::cerr << "volt_df3: " << e.what() << "\n";
        return 1;
    }
    return 0;
}
