#pragma once
// The volume enclosed by the 0.5 isosurface of a trilinearly interpolated density: cells whose
// eight corners all lie above (below) count whole (not at all); cells the surface crosses are
// subsampled n^3 times. This measures what renders, not the plain sum of densities.

#include <openvdb/openvdb.h>

namespace volt::test {

inline double isoVolume(const openvdb::FloatGrid& grid, int n = 4, float iso = 0.5f) {
    const openvdb::CoordBBox box = grid.evalActiveVoxelBoundingBox();
    const auto acc = grid.getConstAccessor();
    double cells = 0.0;
    for (int z = box.min()[2] - 1; z <= box.max()[2]; ++z)
        for (int y = box.min()[1] - 1; y <= box.max()[1]; ++y)
            for (int x = box.min()[0] - 1; x <= box.max()[0]; ++x) {
                float c[8];
                int above = 0;
                for (int k = 0; k < 8; ++k) {
                    c[k] = acc.getValue(openvdb::Coord(x + (k & 1), y + ((k >> 1) & 1), z + ((k >> 2) & 1)));
                    above += c[k] > iso;
                }
                if (above == 8) cells += 1.0;
                if (above == 0 || above == 8) continue;
                int inside = 0;
                for (int i = 0; i < n; ++i)
                    for (int j = 0; j < n; ++j)
                        for (int k = 0; k < n; ++k) {
                            const float fx = (i + 0.5f) / n, fy = (j + 0.5f) / n, fz = (k + 0.5f) / n;
                            const float x0 = c[0] + fx * (c[1] - c[0]), x1 = c[2] + fx * (c[3] - c[2]);
                            const float x2 = c[4] + fx * (c[5] - c[4]), x3 = c[6] + fx * (c[7] - c[6]);
                            const float y0 = x0 + fy * (x1 - x0), y1 = x2 + fy * (x3 - x2);
                            inside += y0 + fz * (y1 - y0) > iso;
                        }
                cells += double(inside) / (n * n * n);
            }
    const openvdb::Vec3d h = grid.voxelSize();
    return cells * h[0] * h[1] * h[2];
}

}  // namespace volt::test
