// Writes the benchmark mesh: a (3, 2) torus knot swept by a tube, 512 x 96 quads (98,304
// triangles), as OBJ. Usage: volt_bench_mesh OUT.obj
#include "support/TestMeshes.h"

#include <cmath>
#include <cstdio>

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: volt_bench_mesh OUT.obj\n");
        return 2;
    }
    const int n = 512, m = 96;
    auto knot = [](double t) {
        const double r = 2.0 + std::cos(3.0 * t);
        return openvdb::Vec3d(r * std::cos(2.0 * t), std::sin(3.0 * t), r * std::sin(2.0 * t)) * 10.0;
    };
    volt::TriangleMesh mesh;
    for (int i = 0; i < n; ++i) {
        const double t = 2.0 * M_PI * i / n, dt = 1e-4;
        const openvdb::Vec3d c = knot(t), tangent = (knot(t + dt) - knot(t - dt)).unit();
        const openvdb::Vec3d side = tangent.cross(openvdb::Vec3d(0, 1, 0)).unit(), up = side.cross(tangent);
        for (int j = 0; j < m; ++j) {
            const double a = 2.0 * M_PI * j / m;
            mesh.positions.push_back(c + (side * std::cos(a) + up * std::sin(a)) * 3.0);
        }
    }
    auto id = [&](int i, int j) { return static_cast<unsigned>(((i + n) % n) * m + (j + m) % m); };
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < m; ++j) {
            mesh.triangles.emplace_back(id(i, j), id(i + 1, j), id(i, j + 1));
            mesh.triangles.emplace_back(id(i + 1, j), id(i + 1, j + 1), id(i, j + 1));
        }
    volt::test::writeObj(mesh, argv[1]);
    std::printf("%zu triangles\n", mesh.triangles.size());
}
