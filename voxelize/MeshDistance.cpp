#include "voxelize/MeshDistance.h"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Simple_cartesian.h>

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

MeshDistance::Closest MeshDistance::closest(const openvdb::Vec3d& p) const {
    const K::Point_3 q(p[0], p[1], p[2]);
    const auto [point, it] = impl_->tree.closest_point_and_primitive(q);
    Closest c;
    c.point = openvdb::Vec3d(point.x(), point.y(), point.z());
    c.triangle = static_cast<std::size_t>(it - impl_->triangles.cbegin());
    c.distance = std::sqrt(CGAL::squared_distance(point, q));
    return c;
}

}  // namespace volt
