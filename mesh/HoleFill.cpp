#include "mesh/HoleFill.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/border.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/triangulate_hole.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <array>
#include <cstring>
#include <queue>
#include <unordered_map>
#include <unordered_set>

namespace volt {

namespace {

namespace PMP = CGAL::Polygon_mesh_processing;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;
using openvdb::Vec3d;
using openvdb::Vec3I;

// A patch's triangles are about this many voxels across, at the finest: flat enough at a voxel's
// scale (a sagitta of l^2 / 8R, 0.0125 voxel on a sphere of radius 40), and the fairing's
// system a quarter of what one voxel would make.
constexpr double kPatchVoxels = 2.0;
// How many rings of triangles around each hole CGAL's mesh holds.
constexpr unsigned char kRings = 3;

std::uint64_t edgeKey(unsigned a, unsigned b) { return (std::uint64_t(std::min(a, b)) << 32) | std::max(a, b); }

struct PointHash {
    std::size_t operator()(const Point& p) const {
        std::size_t h = 0;
        for (int a = 0; a < 3; ++a) {
            const double v = p[a] == 0.0 ? 0.0 : p[a];
            std::uint64_t bits;
            std::memcpy(&bits, &v, sizeof bits);
            h ^= std::hash<std::uint64_t>()(bits) + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
        }
        return h;
    }
};

// Faces of a patch take the border triangle of the hole nearest them in steps across the patch.
void assignBorders(const Mesh& sm, const std::vector<Mesh::Face_index>& patch,
                   const std::vector<std::size_t>& triangleOfFace, std::unordered_map<Mesh::Face_index, std::size_t>& of) {
    std::queue<Mesh::Face_index> queue;
    for (const Mesh::Face_index f : patch) of.emplace(f, std::size_t(-1));
    for (const Mesh::Face_index f : patch)
        for (const auto h : CGAL::halfedges_around_face(sm.halfedge(f), sm)) {
            const Mesh::Face_index g = sm.face(sm.opposite(h));
            if (g == Mesh::null_face() || of.count(g) || g.idx() >= triangleOfFace.size()) continue;
            of[f] = triangleOfFace[g.idx()];
            queue.push(f);
            break;
        }
    while (!queue.empty()) {
        const Mesh::Face_index f = queue.front();
        queue.pop();
        for (const auto h : CGAL::halfedges_around_face(sm.halfedge(f), sm)) {
            const Mesh::Face_index g = sm.face(sm.opposite(h));
            const auto it = g == Mesh::null_face() ? of.end() : of.find(g);
            if (it == of.end() || it->second != std::size_t(-1)) continue;
            it->second = of[f];
            queue.push(g);
        }
    }
}

// Triangulates each simple loop of `ring` (split where it passes a vertex again) between its
// own points, the third corners of its border triangles steering the search away from folds
// (CGAL's triangulate_hole_polyline); no refinement or fairing, which need the loop in a mesh.
// Patch triangles run along the ring as its border halfedges do. False when none could be.
template <typename Params>
bool patchPinched(const SolidMesh& mesh, const std::vector<unsigned>& ring,
                  const std::unordered_map<std::uint64_t, std::size_t>& borderTriangle, const Params& params,
                  HolePatches& out) {
    std::vector<std::vector<unsigned>> loops;
    std::vector<unsigned> stack;
    std::unordered_map<unsigned, std::size_t> at;  // position on the stack
    for (std::size_t i = 0; i <= ring.size(); ++i) {
        const unsigned v = ring[i % ring.size()];
        const auto it = at.find(v);
        if (it == at.end()) {
            at.emplace(v, stack.size());
            stack.push_back(v);
            continue;
        }
        loops.emplace_back(stack.begin() + std::ptrdiff_t(it->second), stack.end());
        for (std::size_t k = it->second + 1; k < stack.size(); ++k) at.erase(stack[k]);
        stack.resize(it->second + 1);
    }
    bool any = false;
    for (const std::vector<unsigned>& loop : loops) {
        if (loop.size() < 3) continue;
        std::vector<Point> points, thirds;
        std::vector<std::size_t> borders;
        for (std::size_t i = 0; i < loop.size(); ++i) {
            const unsigned a = loop[i], b = loop[(i + 1) % loop.size()];
            const std::size_t t = borderTriangle.at(edgeKey(a, b));
            const Vec3I& tri = mesh.triangles[t];
            const unsigned c = tri[0] != a && tri[0] != b ? tri[0] : tri[1] != a && tri[1] != b ? tri[1] : tri[2];
            points.emplace_back(mesh.positions[a][0], mesh.positions[a][1], mesh.positions[a][2]);
            thirds.emplace_back(mesh.positions[c][0], mesh.positions[c][1], mesh.positions[c][2]);
            borders.push_back(t);
        }
        std::vector<CGAL::Triple<int, int, int>> patch;
        PMP::triangulate_hole_polyline(points, thirds, std::back_inserter(patch), params);
        if (patch.empty()) continue;
        any = true;
        // The orientation that runs the edge (0, 1) forwards, as the border halfedge does.
        bool flip = false;
        for (const auto& t : patch) {
            const int c[3] = {t.first, t.second, t.third};
            for (int k = 0; k < 3; ++k) {
                if (c[k] == 0 && c[(k + 1) % 3] == 1) flip = false;
                if (c[k] == 1 && c[(k + 1) % 3] == 0) flip = true;
            }
        }
        for (const auto& t : patch) {
            const int first = std::min({t.first, t.second, t.third});
            out.triangles.emplace_back(loop[t.first], flip ? loop[t.third] : loop[t.second],
                                       flip ? loop[t.second] : loop[t.third]);
            out.border.push_back(borders[std::size_t(first)]);
        }
    }
    return any;
}

}  // namespace

HolePatches patchHoles(const SolidMesh& mesh, const std::vector<char>& fill, double voxelSize) {
    HolePatches out;
    // Only the triangles within kRings rings of a border go to CGAL: the patches are made and
    // faired there (fairing holds the vertices around a hole fixed and reaches two rings into
    // them), so the cost follows the holes' surroundings, not the mesh.
    std::vector<unsigned char> ring(mesh.positions.size(), kRings);
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
        for (int k = 0; k < 3 && fill[t]; ++k)
            if (mesh.border[t] >> k & 1) ring[mesh.triangles[t][k]] = ring[mesh.triangles[t][(k + 1) % 3]] = 0;
    auto nearest = [&](const Vec3I& tri) { return std::min({ring[tri[0]], ring[tri[1]], ring[tri[2]]}); };
    for (unsigned char r = 1; r < kRings; ++r)
        for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
            if (fill[t] && nearest(mesh.triangles[t]) == r - 1)
                for (int k = 0; k < 3; ++k) ring[mesh.triangles[t][k]] = std::min(ring[mesh.triangles[t][k]], r);
    // The soup of those triangles, and their border edges (undirected) by triangle.
    std::vector<Point> points;
    std::vector<std::array<std::size_t, 3>> polygons;
    std::vector<std::size_t> triangleOfFace;
    std::vector<unsigned> local(mesh.positions.size(), ~0u);
    std::unordered_map<std::uint64_t, std::size_t> borderTriangle;
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
        if (!fill[t] || nearest(mesh.triangles[t]) >= kRings) continue;
        const Vec3I& tri = mesh.triangles[t];
        std::array<std::size_t, 3> polygon;
        for (int k = 0; k < 3; ++k) {
            unsigned& l = local[tri[k]];
            if (l == ~0u) {
                l = unsigned(points.size());
                const Vec3d& p = mesh.positions[tri[k]];
                points.emplace_back(p[0], p[1], p[2]);
            }
            polygon[k] = l;
            if (mesh.border[t] >> k & 1) borderTriangle.emplace(edgeKey(tri[k], tri[(k + 1) % 3]), t);
        }
        polygons.push_back(polygon);
        triangleOfFace.push_back(t);
    }
    if (borderTriangle.empty()) return out;
    std::unordered_map<Point, unsigned, PointHash> vertexAt;  // welded: one vertex a position
    for (std::size_t v = 0; v < mesh.positions.size(); ++v)
        if (local[v] != ~0u) vertexAt.emplace(points[local[v]], unsigned(v));
    // Non-manifold vertices and edges are split apart (copies of their points).
    if (!PMP::is_polygon_soup_a_polygon_mesh(polygons)) PMP::orient_polygon_soup(points, polygons);
    Mesh sm;
    PMP::polygon_soup_to_polygon_mesh(points, polygons, sm);
    if (sm.number_of_faces() != polygons.size()) return out;  // faces are numbered as polygons
    std::vector<unsigned> vertexOf(sm.number_of_vertices());
    for (const Mesh::Vertex_index v : sm.vertices()) vertexOf[v.idx()] = vertexAt.at(sm.point(v));
    const std::size_t existing = sm.number_of_vertices();

    std::vector<Mesh::Halfedge_index> loops;
    PMP::extract_boundary_cycles(sm, std::back_inserter(loops));
    std::unordered_map<Mesh::Vertex_index, unsigned> added;
    for (const Mesh::Halfedge_index start : loops) {
        // A hole only where every edge is a border: seams between patches cancel.
        std::vector<unsigned> ring;  // its vertices in the mesh, in the border's direction
        bool hole = true;
        CGAL::Bbox_3 box;
        for (const auto h : CGAL::halfedges_around_face(start, sm)) {
            ring.push_back(vertexOf[sm.source(h).idx()]);
            hole = hole && borderTriangle.count(edgeKey(ring.back(), vertexOf[sm.target(h).idx()]));
            box += sm.point(sm.target(h)).bbox();
        }
        if (!hole || ring.size() > kMaxHoleEdges) {
            out.skipped += hole;
            continue;
        }
        // The cubic search over all triangulations only for loops short enough for it.
        const auto params = CGAL::parameters::do_not_use_cubic_algorithm(ring.size() > 400);
        if (std::unordered_set<unsigned>(ring.begin(), ring.end()).size() < ring.size()) {
            // A loop through a pinch: its copies of the pinched vertex are one vertex again in
            // the mesh, where CGAL's patch would fold. Each simple loop is triangulated alone.
            if (patchPinched(mesh, ring, borderTriangle, params, out)) ++out.holes; else ++out.skipped;
            continue;
        }
        const double span = std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin()) +
                                      CGAL::square(box.zmax() - box.zmin()));
        std::vector<Mesh::Face_index> patch;
        std::vector<Mesh::Vertex_index> inner;
        if (span < 2.0 * voxelSize) {
            PMP::triangulate_hole(sm, start, std::back_inserter(patch), params);
        } else {
            // Refined to the rim's edges (CGAL's default density), but no finer than kPatchVoxels:
            // a scan's edges may be far shorter than a voxel, and the fairing's sparse system
            // grows with the patch's vertices.
            double rim = 0.0;
            for (const auto h : CGAL::halfedges_around_face(start, sm))
                rim += std::sqrt(CGAL::squared_distance(sm.point(sm.source(h)), sm.point(sm.target(h))));
            const double density = std::sqrt(2.0) * std::min(1.0, rim / double(ring.size()) / (kPatchVoxels * voxelSize));
            PMP::triangulate_refine_and_fair_hole(sm, start, std::back_inserter(patch), std::back_inserter(inner),
                                                  params.density_control_factor(density));
        }
        // The refined patch lists the triangulation's faces, then them again among its own.
        std::sort(patch.begin(), patch.end());
        patch.erase(std::unique(patch.begin(), patch.end()), patch.end());
        if (patch.empty()) {
            ++out.skipped;
            continue;
        }
        ++out.holes;
        std::unordered_map<Mesh::Face_index, std::size_t> borderOf;
        assignBorders(sm, patch, triangleOfFace, borderOf);
        for (const Mesh::Face_index f : patch) {
            Vec3I tri;
            int k = 0;
            for (const Mesh::Vertex_index v : CGAL::vertices_around_face(sm.halfedge(f), sm)) {
                if (v.idx() < existing) {
                    tri[k++] = vertexOf[v.idx()];
                    continue;
                }
                auto [it, isNew] = added.emplace(v, unsigned(mesh.positions.size() + out.positions.size()));
                if (isNew) out.positions.emplace_back(sm.point(v).x(), sm.point(v).y(), sm.point(v).z());
                tri[k++] = it->second;
            }
            out.triangles.push_back(tri);
            out.border.push_back(borderOf[f] == std::size_t(-1) ? triangleOfFace.front() : borderOf[f]);
        }
    }
    return out;
}

}  // namespace volt
