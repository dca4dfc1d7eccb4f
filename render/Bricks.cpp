#include "render/Bricks.h"

#include "render/CellWalk.h"
#include "render/Isosurface.h"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace volt {

void Brick::cut(const Affine& indexFromWorld, Ray& ray) const {
    const openvdb::Vec3d o = indexFromWorld.apply(ray.origin), d = indexFromWorld.applyLinear(ray.dir);
    double t0 = ray.tMin, t1 = ray.tMax;  // t is the same in both spaces: d is not renormalized
    if (!clipToBox(o, d, lo, hi, t0, t1)) t1 = t0;
    if (!ray.part) ray.part = true, ray.tWhole = ray.tMin;
    ray.tMin = t0, ray.tMax = t1;
}

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Cuts the leaves [begin, end) (their origins) in `box` into n bricks, appended to `out`.
void cut(std::vector<openvdb::Coord>::iterator begin, std::vector<openvdb::Coord>::iterator end, Brick box, int n,
         std::vector<Brick>& out) {
    const std::size_t count = std::size_t(end - begin);
    if (n <= 1 || count < 2) {
        box.leaves = count;
        out.push_back(box);
        return;
    }
    openvdb::Coord lo = *begin, hi = *begin;
    for (auto it = begin; it != end; ++it) lo.minComponent(*it), hi.maxComponent(*it);
    const int axis = int((hi - lo).maxIndex());
    if (hi[axis] == lo[axis]) {  // one leaf wide: no cut between leaves is left
        box.leaves = count;
        out.push_back(box);
        return;
    }
    // The left part takes floor(n / 2) of the n bricks, and its share of the leaves; the cut
    // lies on a leaf face, so that no leaf is split (all of one origin go to one side).
    const int left = n / 2;
    std::sort(begin, end, [axis](const openvdb::Coord& a, const openvdb::Coord& b) { return a[axis] < b[axis]; });
    const std::size_t wanted = std::clamp<std::size_t>(count * std::size_t(left) / std::size_t(n), 1, count - 1);
    // Of the two leaf faces about the wanted count, the nearer to it that leaves both sides some.
    auto leftOf = [&](int plane) {
        return std::partition_point(begin, end, [&](const openvdb::Coord& c) { return c[axis] < plane; });
    };
    const int under = (begin + std::ptrdiff_t(wanted))->operator[](axis);
    const int over = under + int(openvdb::FloatTree::LeafNodeType::DIM);
    const auto a = leftOf(under), b = leftOf(over);
    const std::ptrdiff_t want = std::ptrdiff_t(wanted);
    const bool takeOver = a == begin || (b != end && (b - begin) - want < want - (a - begin));
    const int plane = takeOver ? over : under;
    const auto middle = takeOver ? b : a;
    Brick below = box, above = box;
    below.hi[axis] = plane, above.lo[axis] = plane;
    cut(begin, middle, below, left, out);
    cut(middle, end, above, n - left, out);
}

}  // namespace

std::vector<Brick> cutIntoBricks(const openvdb::FloatGrid& grid, int n) {
    std::vector<openvdb::Coord> origins;
    origins.reserve(grid.tree().leafCount());
    for (auto leaf = grid.tree().cbeginLeaf(); leaf; ++leaf) origins.push_back(leaf->origin());
    std::vector<Brick> bricks;
    cut(origins.begin(), origins.end(), Brick{openvdb::Vec3d(-kInf), openvdb::Vec3d(kInf)}, n, bricks);
    return bricks;
}

BrickPlan planBricks(const Scene& scene, int n, const std::string& label) {
    auto refuse = [&](const std::string& why) {
        throw std::runtime_error(label + ": --distribute bricks: " + why + " (--distribute tiles renders it)");
    };
    auto named = [](const std::string& name, const char* kind, std::size_t i) {
        return name.empty() ? std::string(kind) + " " + std::to_string(i + 1) : "'" + name + "'";
    };
    if (scene.image.adaptive > 0.0 && scene.image.samples > 1)
        refuse("adaptive sampling needs the merged image between its passes; set image.adaptive = 0");
    bool casts = false;
    for (const auto& o : scene.objects) casts |= o->effects.castShadows;
    for (const auto& v : scene.projections) casts |= v->effects.castShadows;
    const BrickField* cut = nullptr;
    BrickPlan plan;
    auto consider = [&](const BrickField& field, const Affine& indexFromWorld, const std::string& name) {
        if (cut && cut->grid().tree().leafCount() >= field.grid().tree().leafCount()) return;
        cut = &field, plan.indexFromWorld = indexFromWorld, plan.volume = name;
    };
    std::size_t seen = 0;
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        const Object& o = *scene.objects[i];
        const std::string name = named(o.name, "object", i);
        if (!o.effects.visible) continue;  // only camera rays are traced: it is not seen
        if (o.material.reflection > 0.0 || o.material.transmission > 0.0)
            refuse(name + " reflects or refracts, and rays that leave a brick are not followed");
        if (!scene.lights.empty() && casts && o.effects.receiveShadows)
            refuse(name + " receives shadows, whose rays cross bricks; set receive_shadows = false on it or "
                          "cast_shadows = false on the objects");
        seen += o.effects.visible;
        if (const auto* iso = dynamic_cast<const Isosurface*>(&o)) consider(iso->field(), iso->indexFromWorld(), name);
    }
    std::string byValue;  // the visible projection merged by value, if any
    for (std::size_t i = 0; i < scene.projections.size(); ++i) {
        const SeenVolume& v = *scene.projections[i];
        const std::string name = named(v.name, "volume", scene.objects.size() + i);
        if (v.partsMerge() == PartsMerge::Not)
            refuse(name + " (an average along the ray) needs the whole ray's samples");
        if (v.partsMerge() == PartsMerge::ByValue && v.effects.visible) byValue = name;
        seen += v.effects.visible;
        consider(v.field(), v.indexFromWorld(), name);
    }
    if (!byValue.empty() && seen > 1)
        refuse(byValue + " (a maximum or minimum along the ray) is merged by its value: it must be the only thing seen");
    if (!cut) refuse("the scene has no volume to cut into bricks");
    plan.merge = !byValue.empty() ? PartsMerge::ByValue : PartsMerge::InDepthOrder;
    plan.bricks = cutIntoBricks(cut->grid(), n);
    return plan;
}

RayPart mergeParts(const RayPart* parts, int n, PartsMerge merge) {
    if (merge == PartsMerge::ByValue) {
        // Parts that saw nothing (through 1) hold no value.
        const RayPart* best = nullptr;
        for (int i = 0; i < n; ++i) {
            const RayPart& p = parts[i];
            if (p.through >= 1.0f) continue;
            if (!best || p.key > best->key || (p.key == best->key && p.tIn < best->tIn)) best = &p;
        }
        return best ? *best : RayPart{};
    }
    thread_local std::vector<int> order;
    order.resize(std::size_t(n));
    for (int i = 0; i < n; ++i) order[std::size_t(i)] = i;
    std::sort(order.begin(), order.end(), [&](int a, int b) { return parts[a].tIn < parts[b].tIn; });
    const int m = n;
    double color[3] = {0.0, 0.0, 0.0}, through = 1.0;
    for (int k = 0; k < m && through > 0.0; ++k) {
        const RayPart& p = parts[order[std::size_t(k)]];
        for (int c = 0; c < 3; ++c) color[c] += through * p.color[c];
        through *= p.through;
    }
    RayPart whole;
    for (int c = 0; c < 3; ++c) whole.color[c] = float(color[c]);
    whole.through = float(through);
    whole.tIn = m > 0 ? parts[order[0]].tIn : 0.0f;
    return whole;
}

}  // namespace volt
