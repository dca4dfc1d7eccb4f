// volt_volume_diff A.vdb B.vdb: how far two volumes' densities are apart, voxel by voxel over
// both grids' active voxels and tiles (same transform required): the largest and mean absolute
// difference, the voxels off by more than 0.5 (a changed inside/outside decision), and each
// one's mass (the sum of density times voxel volume). For judging a change to the voxelizer
// against its previous output.

#include "volume/VolumeFile.h"

#include <openvdb/tools/Composite.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>

int main(int argc, char** argv) {
    if (argc != 3) {
        std::fprintf(stderr, "usage: volt_volume_diff A.vdb B.vdb\n");
        return 2;
    }
    try {
        const volt::Volume a = volt::readVolume(argv[1]), b = volt::readVolume(argv[2]);
        if (a.density->transform() != b.density->transform()) {
            std::fprintf(stderr, "volt_volume_diff: %s and %s have different transforms\n", argv[1], argv[2]);
            return 1;
        }
        const double cell = a.density->transform().voxelVolume();
        double massA = 0.0, massB = 0.0;
        for (auto it = a.density->cbeginValueOn(); it; ++it) massA += *it * it.getVoxelCount() * cell;
        for (auto it = b.density->cbeginValueOn(); it; ++it) massB += *it * it.getVoxelCount() * cell;
        // |a - b| over the union of both topologies, in a copy of a.
        openvdb::FloatGrid::Ptr diff = a.density->deepCopy();
        openvdb::FloatGrid::Ptr minus = b.density->deepCopy();
        for (auto it = minus->beginValueOn(); it; ++it) it.setValue(-*it);
        openvdb::tools::compSum(*diff, *minus);
        double largest = 0.0, sum = 0.0, count = 0.0, flipped = 0.0;
        for (auto it = diff->cbeginValueOn(); it; ++it) {
            const double d = std::abs(*it), n = double(it.getVoxelCount());
            largest = std::max(largest, d);
            sum += d * n;
            count += n;
            if (d > 0.5) flipped += n;
        }
        std::printf(
            "voxels compared %.0f, largest difference %.4g, mean %.4g, off by more than 0.5: %.0f (%.4f%%)\n",
            count, largest, count > 0 ? sum / count : 0.0, flipped,
            count > 0 ? 100.0 * flipped / count : 0.0);
        std::printf("mass %.6g and %.6g (ratio %.6f)\n", massA, massB, massB > 0 ? massA / massB : 0.0);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "volt_volume_diff: %s\n", e.what());
        return 1;
    }
}
