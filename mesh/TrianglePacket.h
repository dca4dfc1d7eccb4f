#pragma once
// Eight triangles laid out for SIMD, one a lane, and their squared distances to a point in one
// branch-free pass that the compiler vectorizes. In float, relative to an anchor near the
// triangles: the error stays about 1e-7 of their size, whatever their coordinates. For ruling
// candidates in and out; the winner's exact closest point is computed apart, in double.
//
//   volt::TrianglePacket k;
//   k.anchor = a0;
//   for (int j = 0; j < k.kLanes; ++j) k.set(j, a[j], b[j], c[j]);  // repeat one to fill unused lanes
//   float d2[volt::TrianglePacket::kLanes];
//   k.distance2(p, d2);

#include <openvdb/Types.h>

#include <algorithm>
#include <cmath>

// Where the processor has AVX2 (nearly every x86-64 since 2013) a function so marked runs a
// clone compiled for it. Measured against four lanes in SSE: the torus knot at 512 samples in
// 0.61 s against 0.91 s, the CAD models in 15% less time. Not under clang (the fuzz build, `make
// fuzz`): clang makes a function multiversioned only where every declaration says so, and the
// callers in other files, seeing the header's plain declaration, were left unresolved at link.
#if defined(__x86_64__) && !defined(__clang__)
#define VOLT_AVX2_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define VOLT_AVX2_CLONES
#endif

namespace volt {

struct TrianglePacket {
    static constexpr int kLanes = 8;
    void set(int lane, const openvdb::Vec3d& a, const openvdb::Vec3d& b, const openvdb::Vec3d& c);
    /// Lane `lane` becomes lane `from` of `other` (moved to this packet's anchor).
    void copy(int lane, const TrianglePacket& other, int from);
    void distance2(const openvdb::Vec3d& p, float out[kLanes]) const;

    openvdb::Vec3d anchor{0.0};
    // Per lane: corner a, edges ab, ac, bc, their inverse squared lengths, the unit normal and
    // the dual vectors u, v giving p's barycentric s = (p - a).u, t = (p - a).v in the plane.
    alignas(32) float a[3][kLanes], ab[3][kLanes], ac[3][kLanes], bc[3][kLanes], n[3][kLanes], u[3][kLanes],
        v[3][kLanes];
    alignas(32) float invAb[kLanes], invAc[kLanes], invBc[kLanes];
};

inline void TrianglePacket::set(int lane, const openvdb::Vec3d& pa, const openvdb::Vec3d& pb,
                                const openvdb::Vec3d& pc) {
    const openvdb::Vec3d e0 = pb - pa, e1 = pc - pa, e2 = pc - pb, normal = e0.cross(e1);
    const double g00 = e0.dot(e0), g01 = e0.dot(e1), g11 = e1.dot(e1), det = normal.lengthSqr();
    const openvdb::Vec3d du = (e0 * g11 - e1 * g01) / det, dv = (e1 * g00 - e0 * g01) / det;
    const openvdb::Vec3d unit = normal / std::sqrt(det);
    for (int k = 0; k < 3; ++k) {
        a[k][lane] = static_cast<float>(pa[k] - anchor[k]);
        ab[k][lane] = static_cast<float>(e0[k]);
        ac[k][lane] = static_cast<float>(e1[k]);
        bc[k][lane] = static_cast<float>(e2[k]);
        n[k][lane] = static_cast<float>(unit[k]);
        u[k][lane] = static_cast<float>(du[k]);
        v[k][lane] = static_cast<float>(dv[k]);
    }
    invAb[lane] = static_cast<float>(1.0 / g00);
    invAc[lane] = static_cast<float>(1.0 / g11);
    invBc[lane] = static_cast<float>(1.0 / e2.dot(e2));
}

inline void TrianglePacket::copy(int lane, const TrianglePacket& o, int from) {
    for (int k = 0; k < 3; ++k) {
        a[k][lane] = static_cast<float>(o.a[k][from] + (o.anchor[k] - anchor[k]));
        ab[k][lane] = o.ab[k][from], ac[k][lane] = o.ac[k][from], bc[k][lane] = o.bc[k][from];
        n[k][lane] = o.n[k][from], u[k][lane] = o.u[k][from], v[k][lane] = o.v[k][from];
    }
    invAb[lane] = o.invAb[from], invAc[lane] = o.invAc[from], invBc[lane] = o.invBc[from];
}

// Inside the triangle (s, t >= 0, s + t <= 1) the distance is to its plane; outside, to the
// nearest of its three edges.
// Eight lanes fill an AVX register: the searches that call this are compiled twice
// (VOLT_AVX2_CLONES), for AVX2 and for plain x86-64, one chosen at load time.
inline void TrianglePacket::distance2(const openvdb::Vec3d& p, float out[kLanes]) const {
    const float px = static_cast<float>(p[0] - anchor[0]), py = static_cast<float>(p[1] - anchor[1]),
                pz = static_cast<float>(p[2] - anchor[2]);
    // By value, unlike std::min, so that the loop stays free of branches and vectorizes.
    auto lesser = [](float x, float y) { return x < y ? x : y; };
    auto clamp01 = [](float t) { return t < 0.0f ? 0.0f : (t > 1.0f ? 1.0f : t); };
    for (int j = 0; j < kLanes; ++j) {
        const float qx = px - a[0][j], qy = py - a[1][j], qz = pz - a[2][j];
        const float t0 = clamp01((qx * ab[0][j] + qy * ab[1][j] + qz * ab[2][j]) * invAb[j]);
        const float x0 = qx - t0 * ab[0][j], y0 = qy - t0 * ab[1][j], z0 = qz - t0 * ab[2][j];
        const float t1 = clamp01((qx * ac[0][j] + qy * ac[1][j] + qz * ac[2][j]) * invAc[j]);
        const float x1 = qx - t1 * ac[0][j], y1 = qy - t1 * ac[1][j], z1 = qz - t1 * ac[2][j];
        const float rx = qx - ab[0][j], ry = qy - ab[1][j], rz = qz - ab[2][j];
        const float t2 = clamp01((rx * bc[0][j] + ry * bc[1][j] + rz * bc[2][j]) * invBc[j]);
        const float x2 = rx - t2 * bc[0][j], y2 = ry - t2 * bc[1][j], z2 = rz - t2 * bc[2][j];
        const float edges = lesser(lesser(x0 * x0 + y0 * y0 + z0 * z0, x1 * x1 + y1 * y1 + z1 * z1),
                                   x2 * x2 + y2 * y2 + z2 * z2);
        const float s = qx * u[0][j] + qy * u[1][j] + qz * u[2][j];
        const float t = qx * v[0][j] + qy * v[1][j] + qz * v[2][j];
        const float h = qx * n[0][j] + qy * n[1][j] + qz * n[2][j];
        const bool inside = (s >= 0.0f) & (t >= 0.0f) & (s + t <= 1.0f);
        out[j] = inside ? h * h : edges;
    }
}

}  // namespace volt
