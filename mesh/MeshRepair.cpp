#include "mesh/MeshRepair.h"

#include "mesh/MeshDistance.h"
#include "mesh/Rims.h"
#include "mesh/WindingNumber.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <memory>
#include <numeric>
#include <queue>
#include <unordered_map>

#include <tbb/parallel_for.h>
#include <tbb/parallel_sort.h>

namespace volt {

using openvdb::Vec3d;
using openvdb::Vec3I;

namespace {

struct PositionHash {
    std::size_t operator()(const Vec3d& p) const {
        std::size_t h = 0;
        for (int a = 0; a < 3; ++a) {
            double v = p[a] == 0.0 ? 0.0 : p[a];  // +0 and -0 weld
            std::uint64_t bits;
            std::memcpy(&bits, &v, sizeof bits);
            h ^= std::hash<std::uint64_t>()(bits) + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
        }
        return h;
    }
};

// Does triangle t traverse the edge (a -> b) forwards?
bool traverses(const Vec3I& t, unsigned a, unsigned b) {
    for (int k = 0; k < 3; ++k)
        if (t[k] == a && t[(k + 1) % 3] == b) return true;
    return false;
}

// A part whose holes span at most this fraction of its area is nearly closed: a closed part with
// slits and small gaps, a long open pipe. It is a solid without further test.
constexpr double kSmallHoles = 0.1;
// Otherwise a part is a solid when its faces lie on the winding number's step from outside to
// inside: the whole mesh's winding number at a face, less the face's own jump, is 1/2 on a
// closed surface and 0 on a lone sheet, where the 0.5 threshold falls on the sheet itself. A
// part whose faces are on average at least this far from a whole number (the winding number
// at least 0.8 just behind them and at most 0.2 just in front) encloses what is behind it.
constexpr double kEnclosingMargin = 0.3;
// Faces sampled a part, at most, for that mean, and for all parts together.
constexpr std::size_t kMarginSamples = 128, kMarginBudget = 100000;

// The area-weighted mean over about `samples` of the triangles `tris` of the distance from the
// winding number at their centroids - the mean of its values just in front and just behind - to
// the nearest whole number.
double enclosingMargin(const SolidMesh& m, const WindingNumber& winding, const std::vector<unsigned>& tris,
                       std::size_t samples) {
    const std::size_t step = std::max<std::size_t>(1, tris.size() / samples);
    double sum = 0.0, weight = 0.0;
    for (std::size_t i = 0; i < tris.size(); i += step) {
        const Vec3I& t = m.triangles[tris[i]];
        const Vec3d &a = m.positions[t[0]], &b = m.positions[t[1]], &c = m.positions[t[2]];
        const Vec3d n = (b - a).cross(c - a);
        const double area = 0.5 * n.length();
        const Vec3d centroid = (a + b + c) / 3.0, off = n.unitSafe() * (1e-4 * std::sqrt(area));
        const double w = 0.5 * (winding(centroid + off) + winding(centroid - off));
        sum += area * std::abs(w - std::round(w));
        weight += area;
    }
    return weight > 0.0 ? sum / weight : 0.0;
}

// Parts are components joined by the seams that cancel between them (`cancelling`, for each
// open edge, with the component of each in `componentOf`). How much a part's holes take of it
// is told by its rims: each loop of rim edges spans the vector area half the sum of a x b over
// its edges a -> b. Parts with small holes are solids. Of the others, those whose holes can all
// be patched (no component `seamed`: every open edge the rim of one triangle), that patched are
// at least settings.minSolidThickness thick, and whose faces lie on the winding number's step
// (enclosingMargin): the winding number never has to guess across a large opening, which on CAD
// parts (walls open where they meet others) bulges out. Fills m.part and (when
// settings.findSheets) m.sheet, and counts the parts with holes of each kind.
void findParts(SolidMesh& m, std::size_t components, const std::vector<int>& componentOf,
               const std::vector<std::vector<int>>& cancelling, const std::vector<char>& seamed,
               const RepairSettings& settings, RepairReport& r) {
    std::vector<int> parent(components);
    std::iota(parent.begin(), parent.end(), 0);
    auto root = [](std::vector<int>& up, int c) {
        while (up[c] != c) c = up[c] = up[up[c]];
        return c;
    };
    for (std::size_t o = 0; o < cancelling.size(); ++o)
        for (int other : cancelling[o])
            parent[root(parent, componentOf[o])] = root(parent, componentOf[other]);
    // Loops: rim edges joined at their vertices.
    std::vector<int> loop(m.positions.size());
    std::iota(loop.begin(), loop.end(), 0);
    for (std::size_t t = 0; t < m.triangles.size(); ++t)
        for (int k = 0; k < 3; ++k)
            if (m.rim[t] >> k & 1)
                loop[root(loop, int(m.triangles[t][k]))] = root(loop, int(m.triangles[t][(k + 1) % 3]));
    // Areas, and six times the volumes enclosed once each loop is closed by a fan from one of
    // its points (about a point of the part, so that far-off parts lose no precision).
    std::vector<double> area(components, 0.0), volume6(components, 0.0);
    std::vector<int> anchor(components, -1);
    struct Span {
        int from = -1;        ///< a vertex of the part on the loop: the fan's apex
        Vec3d area{0.0};
    };
    std::unordered_map<std::uint64_t, Span> spanned;  // by (part, loop)
    for (std::size_t t = 0; t < m.triangles.size(); ++t) {
        const int p = root(parent, m.component[t]);
        const Vec3I& tri = m.triangles[t];
        if (anchor[p] < 0) anchor[p] = int(tri[0]);
        const Vec3d &c = m.positions[anchor[p]], a = m.positions[tri[0]] - c, b = m.positions[tri[1]] - c,
                    d = m.positions[tri[2]] - c;
        area[p] += 0.5 * (b - a).cross(d - a).length();
        volume6[p] += a.dot(b.cross(d));
        for (int k = 0; k < 3; ++k) {
            if (!(m.rim[t] >> k & 1)) continue;
            // The vector area about a point of the loop: exact for a closed loop; for a chain that
            // cancelled seams or other parts' rims continue, about a point that may lie far off,
            // which overstates the hole (the part stays a sheet, as it did before the fill).
            const int l = root(loop, int(tri[k]));
            Span& span = spanned[std::uint64_t(p) << 32 | unsigned(l)];
            if (span.from < 0) span.from = int(tri[k]);
            const Vec3d &from = m.positions[tri[k]], &to = m.positions[tri[(k + 1) % 3]];
            span.area += 0.5 * (from - m.positions[l]).cross(to - m.positions[l]);
            // The volume closed by a fan from a point of the part's own edges on the loop.
            const Vec3d& o = m.positions[span.from];
            volume6[p] += (o - c).dot((to - c).cross(from - c));  // the fan's triangle (o, to, from)
        }
    }
    std::vector<double> holes(components, 0.0);
    for (const auto& [key, span] : spanned) holes[key >> 32] += span.area.length();
    // The parts with more than small holes are sheets, unless every hole can be patched, patched
    // they are thick enough, and their faces lie on the winding number's step.
    std::vector<char> partSheet(components, 0), partSeamed(components, 0);
    for (std::size_t c = 0; c < components; ++c) partSeamed[root(parent, int(c))] |= seamed[c];
    std::vector<int> tested(components, -1);  // of a part whose faces are tested: its place in `open`
    std::vector<std::vector<unsigned>> open;  // their triangles
    for (int p = 0; p < int(components) && settings.findSheets; ++p) {
        if (root(parent, p) != p || holes[p] <= kSmallHoles * area[p]) continue;
        if (partSeamed[p] || 2.0 * std::abs(volume6[p]) / 6.0 < settings.minSolidThickness * (area[p] + holes[p]))
            partSheet[p] = 1;
        else
            tested[p] = int(open.size()), open.emplace_back();
    }
    for (std::size_t t = 0; t < m.triangles.size(); ++t)
        if (const int i = tested[root(parent, m.component[t])]; i >= 0) open[std::size_t(i)].push_back(unsigned(t));
    if (!open.empty()) {
        // Thousands of small parts share the samples: the cost stays near that of one large part.
        const std::size_t samples = std::clamp<std::size_t>(kMarginBudget / open.size(), 1, kMarginSamples);
        const WindingNumber winding(m.positions, m.triangles);
        std::vector<double> margin(open.size());
        tbb::parallel_for(std::size_t(0), open.size(),
                          [&](std::size_t i) { margin[i] = enclosingMargin(m, winding, open[i], samples); });
        for (int p = 0; p < int(components); ++p)
            if (tested[p] >= 0) partSheet[p] = margin[std::size_t(tested[p])] < kEnclosingMargin;
    }
    for (int p = 0; p < int(components); ++p) {
        if (holes[p] <= 0.0 || root(parent, p) != p) continue;
        ++(partSheet[p] ? r.sheetParts : r.holedParts);
    }
    m.sheet.resize(m.triangles.size());
    m.part.resize(m.triangles.size());
    for (std::size_t t = 0; t < m.triangles.size(); ++t) {
        m.part[t] = root(parent, m.component[t]);
        m.sheet[t] = partSheet[m.part[t]];
    }
}

// --- The phases of repairForSolid, in order ---------------------------------------------------

// Welds equal positions into out.positions; returns each input vertex's welded index.
std::vector<unsigned> weld(const TriangleMesh& mesh, SolidMesh& out, RepairReport& r) {
    std::unordered_map<Vec3d, unsigned, PositionHash> index;
    std::vector<unsigned> remap(mesh.positions.size());
    for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
        auto [it, added] = index.emplace(mesh.positions[i], static_cast<unsigned>(out.positions.size()));
        if (added) out.positions.push_back(mesh.positions[i]);
        remap[i] = it->second;
    }
    r.weldedVertices = mesh.positions.size() - out.positions.size();
    return remap;
}

// Keeps the welded triangles that are neither degenerate nor duplicates (sorting the sorted
// corner triples finds these), in the file's order, with their source triangles.
void keepProperTriangles(const TriangleMesh& mesh, const std::vector<unsigned>& remap, SolidMesh& out,
                         RepairReport& r) {
    std::vector<std::pair<std::array<unsigned, 3>, std::size_t>> keyed;
    keyed.reserve(mesh.triangles.size());
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
        const Vec3I tri(remap[mesh.triangles[t][0]], remap[mesh.triangles[t][1]],
                        remap[mesh.triangles[t][2]]);
        const Vec3d &a = out.positions[tri[0]], &b = out.positions[tri[1]], &c = out.positions[tri[2]];
        const double scale = std::max({(b - a).lengthSqr(), (c - a).lengthSqr(), (c - b).lengthSqr()});
        if (tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2] ||
            (b - a).cross(c - a).lengthSqr() <= 1e-24 * scale * scale) {
            ++r.degenerate;
            continue;
        }
        std::array<unsigned, 3> key{tri[0], tri[1], tri[2]};
        std::sort(key.begin(), key.end());
        keyed.emplace_back(key, t);
    }
    tbb::parallel_sort(keyed.begin(), keyed.end());
    std::vector<std::size_t> kept;
    for (std::size_t i = 0; i < keyed.size(); ++i) {
        if (i > 0 && keyed[i].first == keyed[i - 1].first)
            ++r.duplicates;
        else
            kept.push_back(keyed[i].second);
    }
    std::sort(kept.begin(), kept.end());  // keep the file's order
    for (std::size_t t : kept) {
        out.triangles.emplace_back(remap[mesh.triangles[t][0]], remap[mesh.triangles[t][1]],
                                   remap[mesh.triangles[t][2]]);
        out.source.push_back(t);
    }
}

// The mesh's edges, as (undirected key, 3 * triangle + corner) sorted by key: the triangles
// around an edge are one run, and run[3 t + k] gives the run (first, count) of triangle t's edge k.
// Each edge is named as it was before any flip: (original[t][k], original[t][k + 1]), reversed
// while flipped[t].
struct Edges {
    std::vector<std::pair<std::uint64_t, unsigned>> sorted;
    std::vector<std::pair<unsigned, unsigned>> run;
    std::vector<Vec3I> original;
    std::vector<char> flipped;

    explicit Edges(const std::vector<Vec3I>& triangles) : original(triangles), flipped(triangles.size(), 0) {
        const std::size_t n = triangles.size();
        sorted.resize(3 * n);
        for (std::size_t t = 0; t < n; ++t)
            for (int k = 0; k < 3; ++k) {
                const unsigned a = triangles[t][k], b = triangles[t][(k + 1) % 3];
                sorted[3 * t + k] = {(std::uint64_t(std::min(a, b)) << 32) | std::max(a, b),
                                     static_cast<unsigned>(3 * t + k)};
            }
        tbb::parallel_sort(sorted.begin(), sorted.end());
        run.resize(3 * n);
        for (std::size_t i = 0; i < sorted.size();) {
            std::size_t j = i;
            while (j < sorted.size() && sorted[j].first == sorted[i].first) ++j;
            for (std::size_t e = i; e < j; ++e)
                run[sorted[e].second] = {static_cast<unsigned>(i), static_cast<unsigned>(j - i)};
            i = j;
        }
    }
    std::pair<unsigned, unsigned> directed(unsigned t, unsigned k) const {
        const unsigned a = original[t][k], b = original[t][(k + 1) % 3];
        return flipped[t] ? std::make_pair(b, a) : std::make_pair(a, b);
    }
    void flip(SolidMesh& out, unsigned t) {
        std::swap(out.triangles[t][1], out.triangles[t][2]);
        flipped[t] ^= 1;
    }
};

// Orients each component consistently across its manifold edges (two triangles an edge);
// fills component (each triangle's) and returns each component's triangles.
std::vector<std::vector<unsigned>> orientComponents(SolidMesh& out, Edges& edges, std::vector<int>& component,
                                                    RepairReport& r) {
    const std::size_t n = out.triangles.size();
    component.assign(n, -1);
    std::vector<std::vector<unsigned>> members;
    for (std::size_t seed = 0; seed < n; ++seed) {
        if (component[seed] >= 0) continue;
        const int id = static_cast<int>(members.size());
        members.emplace_back();
        std::queue<unsigned> queue;
        queue.push(static_cast<unsigned>(seed));
        component[seed] = id;
        while (!queue.empty()) {
            const unsigned t = queue.front();
            queue.pop();
            members[id].push_back(t);
            for (int k = 0; k < 3; ++k) {
                const auto [first, count] = edges.run[3 * t + k];
                if (count != 2) continue;
                const unsigned e0 = edges.sorted[first].second / 3, e1 = edges.sorted[first + 1].second / 3;
                const unsigned u = e0 == t ? e1 : e0;
                if (component[u] >= 0) continue;
                const auto [a, b] = edges.directed(t, unsigned(k));
                if (traverses(out.triangles[u], a, b)) {  // same direction: u is flipped
                    edges.flip(out, u);
                    ++r.reoriented;
                }
                component[u] = id;
                queue.push(u);
            }
        }
    }
    r.components = members.size();
    return members;
}

// Turns inside-out components outward, unless they are cavities in another component.
void turnOutward(SolidMesh& out, Edges& edges, const std::vector<std::vector<unsigned>>& members,
                 RepairReport& r) {
    std::vector<std::size_t> insideOut;
    for (std::size_t m = 0; m < members.size(); ++m) {
        const auto& tris = members[m];
        Vec3d centroid(0.0);
        double area = 0.0;
        for (unsigned t : tris) {
            const Vec3d &a = out.positions[out.triangles[t][0]], &b = out.positions[out.triangles[t][1]],
                        &c = out.positions[out.triangles[t][2]];
            const double A = 0.5 * (b - a).cross(c - a).length();
            centroid += (a + b + c) * (A / 3.0);
            area += A;
        }
        centroid /= area;
        double volume = 0.0;
        for (unsigned t : tris) {
            const Vec3d a = out.positions[out.triangles[t][0]] - centroid,
                        b = out.positions[out.triangles[t][1]] - centroid,
                        c = out.positions[out.triangles[t][2]] - centroid;
            volume += a.dot(b.cross(c)) / 6.0;
        }
        // An open patch encloses nothing to speak of: it is left as it is.
        if (volume < -0.01 * area * std::sqrt(area)) insideOut.push_back(m);
    }
    // A component is a cavity when a point of it lies inside the others: their winding number
    // there is that of the whole mesh less its own.
    std::unique_ptr<WindingNumber> whole;
    if (!insideOut.empty() && members.size() > 1)
        whole = std::make_unique<WindingNumber>(out.positions, out.triangles);
    std::vector<char> cavity(insideOut.size(), 0);
    for (std::size_t i = 0; i < insideOut.size() && whole; ++i) {
        const auto& tris = members[insideOut[i]];
        std::vector<Vec3I> own;
        for (unsigned t : tris) own.push_back(out.triangles[t]);
        const Vec3d probe = out.positions[own[0][0]];
        cavity[i] = (*whole)(probe)-WindingNumber(out.positions, own)(probe) > 0.5;
    }
    for (std::size_t i = 0; i < insideOut.size(); ++i) {
        if (cavity[i]) continue;
        for (unsigned t : members[insideOut[i]]) edges.flip(out, t);
        r.reoriented += members[insideOut[i]].size();
    }
}

// Which components may be signed by pseudo-normals alone: closed, manifold, and apart from the
// others' boxes.
std::vector<char> cleanComponents(const SolidMesh& out, const Edges& edges,
                                  const std::vector<std::vector<unsigned>>& members) {
    std::vector<char> clean(members.size(), 1);
    std::vector<openvdb::BBoxd> boxes(members.size());
    for (std::size_t m = 0; m < members.size(); ++m)
        for (unsigned t : members[m])
            for (int k = 0; k < 3; ++k) {
                if (edges.run[3 * t + k].second != 2) clean[m] = 0;
                boxes[m].expand(out.positions[out.triangles[t][k]]);
            }
    for (std::size_t m = 0; m < members.size(); ++m)
        for (std::size_t o = m + 1; o < members.size(); ++o)
            if (boxes[m].hasOverlap(boxes[o])) clean[m] = clean[o] = 0;
    return clean;
}

// The open edges (whose triangles' directions do not cancel), each with its run in the sorted
// edges, which are rims (`real`) unless other open edges lying on them cancel them (mesh/Rims.h).
struct OpenEdges {
    std::vector<RimSegment> segments;
    std::vector<std::pair<unsigned, unsigned>> runs;  // first, end in Edges::sorted
    std::vector<char> real;
    std::vector<std::vector<int>> cancelling;
    std::vector<int> componentOf;
};

// Counts the report's boundary and non-manifold edges and marks out.rim and out.border.
OpenEdges findRims(SolidMesh& out, const Edges& edges, const RepairSettings& settings, RepairReport& r) {
    OpenEdges open;
    const auto& sorted = edges.sorted;
    for (std::size_t i = 0; i < sorted.size();) {
        std::size_t j = i;
        int net = 0;
        for (; j < sorted.size() && sorted[j].first == sorted[i].first; ++j) {
            const auto [a, b] = edges.directed(sorted[j].second / 3, sorted[j].second % 3);
            net += a < b ? 1 : -1;
        }
        r.boundaryEdges += j - i == 1;
        r.nonManifoldEdges += j - i > 2;
        if (net != 0) {
            const unsigned a = unsigned(sorted[i].first >> 32), b = unsigned(sorted[i].first & 0xffffffffu);
            open.segments.push_back({out.positions[a], out.positions[b], net});
            open.runs.emplace_back(unsigned(i), unsigned(j));
        }
        i = j;
    }
    open.real = uncancelledRims(open.segments, settings.rimTolerance, &open.cancelling);
    const std::size_t n = out.triangles.size();
    out.rim.assign(n, 0);
    out.border.assign(n, 0);
    for (std::size_t o = 0; o < open.segments.size(); ++o) {
        if (!open.real[o]) continue;
        ++r.rimEdges;
        const bool alone = open.runs[o].second - open.runs[o].first == 1;
        for (unsigned e = open.runs[o].first; e < open.runs[o].second; ++e) {
            const unsigned t = sorted[e].second / 3;
            const auto [a, b] = edges.directed(t, sorted[e].second % 3);
            for (int k = 0; k < 3; ++k)
                if (out.triangles[t][k] == a && out.triangles[t][(k + 1) % 3] == b) {
                    out.rim[t] |= char(1 << k);
                    if (alone) out.border[t] |= char(1 << k);
                }
        }
    }
    open.componentOf.resize(open.segments.size());
    for (std::size_t o = 0; o < open.segments.size(); ++o)
        open.componentOf[o] = out.component[sorted[open.runs[o].first].second / 3];
    return open;
}

// The components some of whose holes cannot be patched (mesh/HoleFill.h): a rim of more than
// one triangle, or a loop that runs on along a seam (a cancelled open edge at a vertex of a rim).
std::vector<char> seamedComponents(const SolidMesh& out, const Edges& edges, const OpenEdges& open,
                                   std::size_t components) {
    std::vector<char> seamed(components, 0), onRim(out.positions.size(), 0);
    auto ends = [&](std::size_t o) {
        const std::uint64_t key = edges.sorted[open.runs[o].first].first;
        return std::make_pair(unsigned(key >> 32), unsigned(key & 0xffffffffu));
    };
    for (std::size_t o = 0; o < open.segments.size(); ++o)
        if (open.real[o]) onRim[ends(o).first] = onRim[ends(o).second] = 1;
    for (std::size_t o = 0; o < open.segments.size(); ++o) {
        const auto [a, b] = ends(o);
        if (open.real[o] ? open.runs[o].second - open.runs[o].first != 1 : onRim[a] || onRim[b])
            seamed[open.componentOf[o]] = 1;
    }
    return seamed;
}

}  // namespace

SolidMesh repairForSolid(const TriangleMesh& mesh, const RepairSettings& settings, RepairReport* report) {
    RepairReport r;
    SolidMesh out;
    keepProperTriangles(mesh, weld(mesh, out, r), out, r);
    const std::size_t n = out.triangles.size();
    Edges edges(out.triangles);
    std::vector<int> component;
    const std::vector<std::vector<unsigned>> members = orientComponents(out, edges, component, r);
    turnOutward(out, edges, members, r);
    const std::vector<char> clean = cleanComponents(out, edges, members);
    out.clean.resize(n);
    for (std::size_t t = 0; t < n; ++t) out.clean[t] = clean[component[t]];
    out.component = std::move(component);
    const OpenEdges open = findRims(out, edges, settings, r);
    const std::vector<char> seamed = seamedComponents(out, edges, open, members.size());
    out.patchable.resize(n);
    for (std::size_t t = 0; t < n; ++t) out.patchable[t] = !seamed[out.component[t]];
    findParts(out, members.size(), open.componentOf, open.cancelling, seamed, settings, r);
    std::vector<char> sheetComponent(members.size(), 0);
    for (std::size_t t = 0; t < n; ++t) sheetComponent[out.component[t]] |= out.sheet[t];
    r.sheetComponents = std::size_t(std::count(sheetComponent.begin(), sheetComponent.end(), 1));
    if (report) *report = r;
    return out;
}

SolidMesh selectTriangles(const SolidMesh& mesh, const std::vector<char>& flags, bool value) {
    SolidMesh out;
    out.positions = mesh.positions;
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
        if ((flags[t] != 0) != value) continue;
        out.triangles.push_back(mesh.triangles[t]);
        out.source.push_back(mesh.source[t]);
        out.clean.push_back(mesh.clean[t]);
        out.component.push_back(mesh.component[t]);
        out.part.push_back(mesh.part[t]);
        out.rim.push_back(mesh.rim[t]);
        out.border.push_back(mesh.border[t]);
        out.patchable.push_back(mesh.patchable[t]);
        out.sheet.push_back(mesh.sheet[t]);
    }
    return out;
}

std::size_t excludeSelfIntersecting(SolidMesh& mesh, const MeshDistance& tree) {
    // Only a clean component can lose by it; it is apart from the others, so only its own
    // triangles can cross it.
    const std::vector<char> crossing =
        selfIntersectingTriangles(tree, mesh.positions, mesh.triangles, &mesh.clean);
    std::vector<char> crossed(mesh.triangles.size(), 0);  // by component
    for (std::size_t t = 0; t < crossing.size(); ++t)
        if (crossing[t]) crossed[mesh.component[t]] = 1;
    for (std::size_t t = 0; t < crossing.size(); ++t)
        if (crossed[mesh.component[t]]) mesh.clean[t] = 0;
    return std::size_t(std::count(crossing.begin(), crossing.end(), 1));
}

}  // namespace volt
