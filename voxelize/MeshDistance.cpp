#include "voxelize/MeshDistance.h"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/box_intersection_d.h>

#include <cmath>

namespace volt {
namespace {

using K = CGAL::Simple_cartesian<double>;
using Triangles = std::vector<K::Triangle_3>;
using Primitive = CGAL::AABB_triangle_primitive<K, Triangles::const_iterator>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>>;

}  // namespace

struct MeshDistance::Impl {
    Triangles triangles;
    Tree tree;
};

MeshDistance::MeshDistance(const std::vector<openvdb::Vec3d>& positions, const std::vector<openvdb::Vec3I>& triangles)
    : impl_(std::make_unique<Impl>()) {
    auto point = [&](unsigned i) { return K::Point_3(positions[i][0], positions[i][1], positions[i][2]); };
    impl_->triangles.reserve(triangles.size());
    for (const openvdb::Vec3I& t : triangles) impl_->triangles.emplace_back(point(t[0]), point(t[1]), point(t[2]));
    impl_->tree.insert(impl_->triangles.cbegin(), impl_->triangles.cend());
    impl_->tree.build();
    impl_->tree.accelerate_distance_queries();
    // Build the lazily made search structures now, before threads share the tree.
    if (!impl_->triangles.empty()) impl_->tree.closest_point(impl_->triangles[0].vertex(0));
}

MeshDistance::~MeshDistance() = default;

MeshDistance::Closest MeshDistance::closest(const openvdb::Vec3d& p, const Closest* hint) const {
    const K::Point_3 q(p[0], p[1], p[2]);
    const auto [point, it] =
        hint ? impl_->tree.closest_point_and_primitive(
                   q, {K::Point_3(hint->point[0], hint->point[1], hint->point[2]),
                       impl_->triangles.cbegin() + static_cast<std::ptrdiff_t>(hint->triangle)})
             : impl_->tree.closest_point_and_primitive(q);
    Closest c;
    c.point = openvdb::Vec3d(point.x(), point.y(), point.z());
    c.triangle = static_cast<std::size_t>(it - impl_->triangles.cbegin());
    c.distance = std::sqrt(CGAL::squared_distance(point, q));
    return c;
}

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
