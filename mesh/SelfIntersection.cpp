// selfIntersectingTriangles (declared in mesh/MeshDistance.h), kept apart so that CGAL's
// headers compile in this one file.
#include "mesh/MeshDistance.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/intersections.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <atomic>

namespace volt {

std::vector<char> selfIntersectingTriangles(const MeshDistance& tree,
                                            const std::vector<openvdb::Vec3d>& positions,
                                            const std::vector<openvdb::Vec3I>& triangles,
                                            const std::vector<char>* only) {
    using E = CGAL::Exact_predicates_inexact_constructions_kernel;
    auto point = [&](unsigned i) { return E::Point_3(positions[i][0], positions[i][1], positions[i][2]); };
    auto triangle = [&](std::size_t t) {
        return E::Triangle_3(point(triangles[t][0]), point(triangles[t][1]), point(triangles[t][2]));
    };
    std::vector<std::atomic<char>> hit(triangles.size());
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, triangles.size(), 256),
                      [&](const tbb::blocked_range<std::size_t>& r) {
                          std::vector<std::size_t> candidates;
                          for (std::size_t t = r.begin(); t != r.end(); ++t) {
                              if (only && !(*only)[t]) continue;
                              const openvdb::Vec3I& ta = triangles[t];
                              openvdb::BBoxd box;
                              for (int k = 0; k < 3; ++k) box.expand(positions[ta[k]]);
                              tree.overlapping(box, candidates);
                              for (std::size_t u : candidates) {
                                  if (u <= t && (!only || (*only)[u])) continue;  // each pair once
                                  const openvdb::Vec3I& tb = triangles[u];
                                  bool neighbours = false;  // they touch by construction
                                  for (int i = 0; i < 3; ++i)
                                      for (int j = 0; j < 3; ++j) neighbours |= ta[i] == tb[j];
                                  if (neighbours) continue;
                                  if (CGAL::do_intersect(triangle(t), triangle(u))) hit[t] = hit[u] = 1;
                              }
                          }
                      });
    return std::vector<char>(hit.begin(), hit.end());
}

}  // namespace volt
