// selfIntersectingTriangles (declared in voxelize/MeshDistance.h), kept apart so that CGAL's
// headers compile in this one file.
#include "voxelize/MeshDistance.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/box_intersection_d.h>

namespace volt {

std::vector<char> selfIntersectingTriangles(const std::vector<openvdb::Vec3d>& positions,
                                            const std::vector<openvdb::Vec3I>& triangles) {
    using E = CGAL::Exact_predicates_inexact_constructions_kernel;
    using Box = CGAL::Box_intersection_d::Box_with_handle_d<double, 3, std::size_t, CGAL::Box_intersection_d::ID_EXPLICIT>;
    auto point = [&](unsigned i) { return E::Point_3(positions[i][0], positions[i][1], positions[i][2]); };
    std::vector<Box> boxes;
    boxes.reserve(triangles.size());
    for (std::size_t t = 0; t < triangles.size(); ++t) {
        const auto b = point(triangles[t][0]).bbox() + point(triangles[t][1]).bbox() + point(triangles[t][2]).bbox();
        boxes.emplace_back(b, t);
    }
    std::vector<char> hit(triangles.size(), 0);
    CGAL::box_self_intersection_d(boxes.begin(), boxes.end(), [&](const Box& a, const Box& b) {
        const openvdb::Vec3I &ta = triangles[a.handle()], &tb = triangles[b.handle()];
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j)
                if (ta[i] == tb[j]) return;  // neighbours touch by construction
        const E::Triangle_3 x(point(ta[0]), point(ta[1]), point(ta[2])), y(point(tb[0]), point(tb[1]), point(tb[2]));
        if (CGAL::do_intersect(x, y)) hit[a.handle()] = hit[b.handle()] = 1;
    });
    return hit;
}

}  // namespace volt
