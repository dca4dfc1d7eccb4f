#include "csg/SampleSolid.h"

#include "csg/Distances.h"

#include "util/BoxTree.h"
#include "util/LargeStack.h"
#include "util/MemoryBudget.h"
#include "voxelize/SparseWriter.h"
#include "voxelize/VoxelizeMesh.h"

#include <openvdb/tools/GridTransformer.h>
#include <openvdb/tools/Interpolation.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>

namespace volt::csg {
namespace {

using openvdb::BBoxd;
using openvdb::Coord;
using openvdb::CoordBBox;
using openvdb::Vec3d;
using openvdb::Vec3s;

enum class Class { Outside, Inside, Mixed };

struct Sample {
    float density;
    Vec3s color;
};

struct Frame {
    double voxelSize;
    Filter filter;
    Vec3d world(const Coord& ijk) const { return ijk.asVec3d() * voxelSize; }
};

// One thread's accessors to the operands' grids, by GridNode::slot, and its scratch space: a stack
// of operand indices that nested operations push onto and pop.
struct Readers {
    std::vector<openvdb::FloatGrid::ConstAccessor> density;
    std::vector<std::optional<openvdb::Vec3SGrid::ConstAccessor>> color;
    std::vector<std::uint32_t> operands;
};

class Node {
public:
    virtual ~Node() = default;
    virtual BBoxd bounds() const = 0;  ///< world space; infinite where unbounded
    /// Conservative: Inside or Outside only where every voxel of the cell is.
    virtual Class classify(const CoordBBox& cell, Readers& r) const = 0;
    virtual Sample sample(const Coord& ijk, Readers& r) const = 0;
};
using NodePtr = std::unique_ptr<Node>;

BBoxd infiniteBox() {
    const double inf = std::numeric_limits<double>::infinity();
    return {Vec3d(-inf), Vec3d(inf)};
}

bool finite(const BBoxd& b) {
    for (int a = 0; a < 3; ++a)
        if (!std::isfinite(b.min()[a]) || !std::isfinite(b.max()[a])) return false;
    return true;
}

// A primitive under its transform. The local distance times the transform's smallest scale
// bounds the world distance from below and stays 1-Lipschitz; exact for rigid motions and
// uniform scales.
class ShapeNode final : public Node {
public:
    ShapeNode(ShapePtr shape, const Affine& toWorld, double minScale, const Vec3s& color, const Frame& f)
        : shape_(std::move(shape)),
          toWorld_(toWorld),
          toLocal_(toWorld.inverse()),
          scale_(minScale),
          color_(color),
          f_(f) {}

    BBoxd bounds() const override {
        const BBoxd local = shape_->boundsWS();
        if (!finite(local)) return infiniteBox();
        return toWorld_.applyToBox(local);
    }

    Class classify(const CoordBBox& cell, Readers&) const override {
        const Vec3d center = (cell.min().asVec3d() + cell.max().asVec3d()) * (0.5 * f_.voxelSize);
        const double reach =
            shape_->lipschitz() *
            (0.5 * (cell.dim()[0] - 1) * f_.voxelSize * std::sqrt(3.0) + f_.filter.radius * f_.voxelSize);
        const double d = distance(center);
        return d > reach ? Class::Outside : (d < -reach ? Class::Inside : Class::Mixed);
    }

    Sample sample(const Coord& ijk, Readers&) const override {
        return {static_cast<float>(f_.filter.density(distance(f_.world(ijk)) / f_.voxelSize)), color_};
    }

private:
    double distance(const Vec3d& pWS) const { return scale_ * shape_->signedDistance(toLocal_.apply(pWS)); }

    ShapePtr shape_;
    Affine toWorld_, toLocal_;
    double scale_;
    Vec3s color_;
    const Frame& f_;
};

// A sampled grid already in the output's frame: a voxelized mesh or a resampled volume.
class GridNode final : public Node {
public:
    GridNode(Volume v, std::optional<Vec3s> paint, int slot, const Frame& f)
        : v_(std::move(v)), paint_(paint), slot_(slot), f_(f) {}

    const Volume& volume() const { return v_; }

    BBoxd bounds() const override {
        const CoordBBox b = v_.density->evalActiveVoxelBoundingBox();
        if (b.empty()) return {Vec3d(0.0), Vec3d(0.0)};
        return {f_.world(b.min()), f_.world(b.max())};
    }

    // From the tree's structure: a leaf means mixed; tiles are inside (1) or outside (0).
    Class classify(const CoordBBox& cell, Readers& r) const override {
        auto& acc = r.density[slot_];
        bool anyInside = false, anyOutside = false;
        const int step = std::max(1, std::min(kLeafCell, cell.dim()[0]));
        for (int z = cell.min()[2]; z <= cell.max()[2]; z += step)
            for (int y = cell.min()[1]; y <= cell.max()[1]; y += step)
                for (int x = cell.min()[0]; x <= cell.max()[0]; x += step) {
                    const Coord o(x, y, z);
                    if (acc.probeConstLeaf(o)) return Class::Mixed;
                    const float v = acc.getValue(o);
                    if (v >= 1.0f)
                        anyInside = true;
                    else if (v <= 0.0f)
                        anyOutside = true;
                    else
                        return Class::Mixed;
                    if (anyInside && anyOutside) return Class::Mixed;
                }
        return anyInside ? Class::Inside : Class::Outside;
    }

    Sample sample(const Coord& ijk, Readers& r) const override {
        Sample s{r.density[slot_].getValue(ijk), Vec3s(1.0f)};
        if (paint_)
            s.color = *paint_;
        else if (r.color[slot_])
            s.color = r.color[slot_]->getValue(ijk);
        return s;
    }

private:
    Volume v_;
    std::optional<Vec3s> paint_;
    int slot_;
    const Frame& f_;
};

// Union, intersection or difference. Of many operands (a union of 10,000 teeth, a plate less a
// grid of holes), a union's and a difference's cutters are found through a box tree: a cell or voxel
// asks only the operands whose band reaches it, the others being outside there, so the cost follows
// the operands near each voxel, not all of them.
class OperationNode final : public Node {
public:
    OperationNode(Solid::Kind kind, std::vector<NodePtr> operands, const Frame& f)
        : kind_(kind), operands_(std::move(operands)), voxelSize_(f.voxelSize) {
        const std::size_t first = kind_ == Solid::Kind::Difference ? 1 : 0;
        if (kind_ == Solid::Kind::Intersection || operands_.size() - first < kIndexFrom) return;
        const double band = (f.filter.radius + 1.0) * f.voxelSize;
        std::vector<BBoxd> boxes;
        for (std::size_t i = 0; i < operands_.size(); ++i) {
            BBoxd b = operands_[i]->bounds();
            if (i < first || !finite(b)) {
                always_.push_back(static_cast<std::uint32_t>(i));
                continue;
            }
            b.expand(band);
            boxes.push_back(b);
            indexed_.push_back(static_cast<std::uint32_t>(i));
        }
        tree_.emplace(boxes);
    }

    BBoxd bounds() const override {
        std::vector<BBoxd> boxes;
        for (const auto& o : operands_) boxes.push_back(o->bounds());
        return combinedBounds(kind_, boxes);
    }

    Class classify(const CoordBBox& cell, Readers& r) const override {
        const Near near(*this, r, cell);
        return classify(cell, r, near);
    }

    Sample sample(const Coord& ijk, Readers& r) const override {
        const Near near(*this, r, CoordBBox(ijk, ijk));
        Sample best = operand(near, 0).sample(ijk, r);
        for (std::size_t i = 1; i < near.size(); ++i) {
            if (kind_ == Solid::Kind::Union ? best.density >= 1.0f : best.density <= 0.0f) break;
            const Sample s = operand(near, i).sample(ijk, r);
            if (kind_ == Solid::Kind::Union) {
                if (s.density > best.density) best = s;
            } else if (kind_ == Solid::Kind::Intersection) {
                if (s.density < best.density) best = s;
            } else {
                best.density = std::min(best.density, 1.0f - s.density);
            }
        }
        return best;
    }

private:
    static constexpr std::size_t kIndexFrom = 8;

    // The operands that may be non-zero in a box, in their order: all of them, or those the tree
    // finds, pushed on the thread's stack for as long as this lives.
    class Near {
    public:
        Near(const OperationNode& op, Readers& r, const CoordBBox& box) : r_(r), start_(r.operands.size()) {
            if (!op.tree_) {
                count_ = op.operands_.size();
                return;
            }
            const double h = op.voxelSize_;
            r.operands.insert(r.operands.end(), op.always_.begin(), op.always_.end());
            const std::size_t found = r.operands.size();
            op.tree_->overlapping({box.min().asVec3d() * h, box.max().asVec3d() * h}, r.operands);
            for (std::size_t i = found; i < r.operands.size(); ++i)
                r.operands[i] = op.indexed_[r.operands[i]];
            std::inplace_merge(r.operands.begin() + std::ptrdiff_t(start_),
                               r.operands.begin() + std::ptrdiff_t(found), r.operands.end());
            count_ = r.operands.size() - start_;
            indexed_ = true;
        }
        ~Near() { r_.operands.resize(start_); }
        Near(const Near&) = delete;
        Near& operator=(const Near&) = delete;
        std::size_t size() const { return count_; }
        std::size_t at(std::size_t i) const { return indexed_ ? r_.operands[start_ + i] : i; }

    private:
        Readers& r_;
        std::size_t start_, count_ = 0;
        bool indexed_ = false;
    };

    const Node& operand(const Near& near, std::size_t i) const { return *operands_[near.at(i)]; }

    Class classify(const CoordBBox& cell, Readers& r, const Near& near) const {
        if (near.size() == 0) return Class::Outside;  // a union with no operand near
        const Class first = operand(near, 0).classify(cell, r);
        switch (kind_) {
        case Solid::Kind::Union: {
            bool allOutside = first == Class::Outside;
            if (first == Class::Inside) return Class::Inside;
            for (std::size_t i = 1; i < near.size(); ++i) {
                const Class c = operand(near, i).classify(cell, r);
                if (c == Class::Inside) return Class::Inside;
                allOutside &= c == Class::Outside;
            }
            return allOutside ? Class::Outside : Class::Mixed;
        }
        case Solid::Kind::Intersection: {
            bool allInside = first == Class::Inside;
            if (first == Class::Outside) return Class::Outside;
            for (std::size_t i = 1; i < near.size(); ++i) {
                const Class c = operand(near, i).classify(cell, r);
                if (c == Class::Outside) return Class::Outside;
                allInside &= c == Class::Inside;
            }
            return allInside ? Class::Inside : Class::Mixed;
        }
        default: {  // difference: the first minus all others
            if (first == Class::Outside) return Class::Outside;
            bool allOutside = true;
            for (std::size_t i = 1; i < near.size(); ++i) {
                const Class c = operand(near, i).classify(cell, r);
                if (c == Class::Inside) return Class::Outside;
                allOutside &= c == Class::Outside;
            }
            return first == Class::Inside && allOutside ? Class::Inside : Class::Mixed;
        }
        }
    }

    Solid::Kind kind_;
    std::vector<NodePtr> operands_;
    double voxelSize_ = 1.0;
    std::optional<BoxTree> tree_;
    std::vector<std::uint32_t> always_;   ///< operands asked everywhere: a difference's first, unbounded ones
    std::vector<std::uint32_t> indexed_;  ///< the tree's items, as operand indices
};

// Level set values (world units, negative inside) become the filter's profile; the inactive
// inside becomes active tiles of density 1, the inactive outside empty.
void levelSetToDensity(openvdb::FloatGrid& grid, const Frame& f) {
    for (auto it = grid.tree().beginValueAll(); it; ++it) {
        const float v = *it;
        if (it.isValueOn()) {
            const float d = static_cast<float>(f.filter.density(v / f.voxelSize));
            it.setValue(d);
            it.setActiveState(d > 0.0f);
        } else {
            it.setValue(v < 0.0f ? 1.0f : 0.0f);
            it.setActiveState(v < 0.0f);
        }
    }
    grid.tree().root().setBackground(0.0f, false);
    grid.setGridClass(openvdb::GRID_UNKNOWN);
    grid.tree().prune();
}

// The volume under toWorld, resampled into the frame (trilinear).
Volume resampled(const Volume& in, const Affine& toWorld, const Frame& f) {
    auto target = openvdb::math::Transform::createLinearTransform(f.voxelSize);
    Volume out = in;
    openvdb::math::Transform::Ptr source = in.transform().copy();
    source->postMult(toWorld.toMat4());
    if (*source == *target && in.kind == VolumeKind::Sampled) return out;

    auto density = in.density->copyWithNewTree();
    openvdb::FloatGrid::Ptr moved = openvdb::gridPtrCast<openvdb::FloatGrid>(in.density->copyGrid());
    moved->setTransform(source);
    if (in.kind == VolumeKind::LevelSet) moved->setGridClass(openvdb::GRID_LEVEL_SET);
    density->setTransform(target);
    openvdb::tools::resampleToMatch<openvdb::tools::BoxSampler>(*moved, *density);
    if (in.kind == VolumeKind::LevelSet) levelSetToDensity(*density, f);
    out.density = density;
    if (in.color) {
        auto color = in.color->copyWithNewTree();
        openvdb::Vec3SGrid::Ptr movedColor = openvdb::gridPtrCast<openvdb::Vec3SGrid>(in.color->copyGrid());
        movedColor->setTransform(source->copy());
        color->setTransform(target->copy());
        openvdb::tools::resampleToMatch<openvdb::tools::BoxSampler>(*movedColor, *color);
        out.color = color;
    }
    return out;
}

class Compiler {
public:
    explicit Compiler(const Frame& f) : f_(f) {}

    NodePtr compile(const Solid& s, const Affine& toWorld, double minScale, std::optional<Vec3s> paint) {
        switch (s.kind) {
        case Solid::Kind::Shape:
            anyColor_ |= paint.has_value();
            return std::make_unique<ShapeNode>(s.shape, toWorld, minScale, paint.value_or(Vec3s(1.0f)), f_);
        case Solid::Kind::Mesh: {
            TriangleMesh mesh = *s.mesh;
            for (Vec3d& p : mesh.positions) p = toWorld.apply(p);
            VoxelizeSettings settings;
            settings.voxelSize = f_.voxelSize;
            settings.filter = f_.filter;
            return grid(voxelizeMesh(mesh, settings, s.path), paint);
        }
        case Solid::Kind::Volume: return grid(resampled(*s.volume, toWorld, f_), paint);
        case Solid::Kind::Transform:
            return compile(*s.children[0], composed(toWorld, s), minScale * s.minScale, paint);
        case Solid::Kind::Color:
            return compile(*s.children[0], toWorld, minScale, s.color);  // the innermost wins
        default: {
            std::vector<NodePtr> operands;
            for (std::size_t i = 0; i < s.children.size(); ++i)
                gather(*s.children[i], s.kind, i == 0 || s.kind != Solid::Kind::Difference, toWorld, minScale,
                       paint, operands);
            return std::make_unique<OperationNode>(s.kind, std::move(operands), f_);
        }
        }
    }

    // An operand of an operation; one of the same kind below it (through transforms and colors)
    // gives its operands instead - (a | b) | c is a | b | c, (a - b) - c is a - b - c - so that a
    // chain of unions (a loop's, a recursion's) is one node that its box tree serves.
    void gather(const Solid& s, Solid::Kind kind, bool flatten, const Affine& toWorld, double minScale,
                std::optional<Vec3s> paint, std::vector<NodePtr>& operands) {
        if (flatten && s.kind == Solid::Kind::Transform)
            return gather(*s.children[0], kind, true, composed(toWorld, s), minScale * s.minScale, paint,
                          operands);
        if (flatten && s.kind == Solid::Kind::Color)
            return gather(*s.children[0], kind, true, toWorld, minScale, s.color, operands);
        if (!flatten || s.kind != kind) return operands.push_back(compile(s, toWorld, minScale, paint));
        for (std::size_t i = 0; i < s.children.size(); ++i)
            gather(*s.children[i], kind, i == 0 || kind != Solid::Kind::Difference, toWorld, minScale, paint,
                   operands);
    }

    bool anyColor() const { return anyColor_; }

    Readers readers() const {
        Readers r;
        for (const GridNode* g : grids_) {
            r.density.emplace_back(g->volume().density->getConstAccessor());
            r.color.emplace_back();
            if (g->volume().color) r.color.back().emplace(g->volume().color->getConstAccessor());
        }
        return r;
    }

private:
    static Affine composed(const Affine& toWorld, const Solid& transform) {
        const Affine m = toWorld * transform.toParent;
        const double det = m.linear.det();
        if (!std::isfinite(det) || !(std::abs(det) > 1e-200) || !std::isfinite(m.offset.length()))
            throw std::invalid_argument(
                "the transforms around a shape scale or move it beyond what numbers can hold");
        return m;
    }

    NodePtr grid(Volume v, std::optional<Vec3s> paint) {
        anyColor_ |= paint.has_value() || v.color != nullptr;
        auto node = std::make_unique<GridNode>(std::move(v), paint, static_cast<int>(grids_.size()), f_);
        grids_.push_back(node.get());
        return node;
    }

    const Frame& f_;
    std::vector<const GridNode*> grids_;
    bool anyColor_ = false;
};

constexpr int kSmallestCell = 4;

// Before any voxel is written: the top cells the walk must visit (those the model does not leave
// wholly outside), found coarse to fine, and what their leaves and tiles will cost; a model that
// would not fit is refused here. Merging the threads' trees doubles the peak.
class Planner {
public:
    Planner(const Node& root, const Compiler& compiler, const CoordBBox& boxIS, bool color, double limit)
        : root_(root),
          compiler_(compiler),
          boxIS_(boxIS),
          limit_(limit),
          leafBytes_(2.0 * (color ? 8400.0 : 2100.0)),
          tileBytes_(2.0 * (color ? 40.0 : 12.0)) {}

    std::vector<Coord> topCells() {
        int size = kTopCell;
        auto count = [&](int s) {
            double n = 1.0;
            for (int a = 0; a < 3; ++a)
                n *= std::floor(double(boxIS_.max()[a]) / s) - std::floor(double(boxIS_.min()[a]) / s) + 1.0;
            return n;
        };
        while (count(size) > 4096.0) size *= 2;
        const std::vector<Coord> coarse = alignedCells(boxIS_, size);
        tbb::enumerable_thread_specific<std::vector<Coord>> found;
        tbb::parallel_for(tbb::blocked_range<std::size_t>(0, coarse.size(), 1),
                          [&](const tbb::blocked_range<std::size_t>& r) {
                              Readers readers = compiler_.readers();
                              for (std::size_t i = r.begin(); i != r.end(); ++i)
                                  visit(coarse[i], size, readers, found.local());
                          });
        std::vector<Coord> cells;
        for (const auto& f : found) cells.insert(cells.end(), f.begin(), f.end());
        return cells;
    }

    double bytes() const { return bytes_.load(); }

private:
    void visit(const Coord& origin, int size, Readers& readers, std::vector<Coord>& out) {
        const CoordBBox box(origin, origin.offsetBy(size - 1));
        if (!box.hasOverlap(boxIS_) || root_.classify(box, readers) == Class::Outside) return;
        if (size > kTopCell) {
            const int half = size / 2;
            for (int n = 0; n < 8; ++n)
                visit(origin.offsetBy(n & 1 ? half : 0, n & 2 ? half : 0, n & 4 ? half : 0), half, readers,
                      out);
            return;
        }
        out.push_back(origin);
        add(cost(origin, size, readers));
    }

    double cost(const Coord& origin, int size, Readers& readers) const {
        const CoordBBox box(origin, origin.offsetBy(size - 1));
        if (!box.hasOverlap(boxIS_)) return 0.0;
        const Class c = root_.classify(box, readers);
        if (c == Class::Outside) return 0.0;
        if (c == Class::Inside && boxIS_.isInside(box))
            return tileBytes_ * std::pow(size / double(kLeafCell), 3);
        if (size == kLeafCell) return leafBytes_;
        const int half = size / 2;
        double sum = 0.0;
        for (int n = 0; n < 8; ++n)
            sum += cost(origin.offsetBy(n & 1 ? half : 0, n & 2 ? half : 0, n & 4 ? half : 0), half, readers);
        return sum;
    }

    void add(double bytes) {
        double old = bytes_.load();
        while (!bytes_.compare_exchange_weak(old, old + bytes)) {}
        if (old + bytes > limit_)
            throw std::invalid_argument("at this voxel size the volume would need more than the " +
                                        formatGiB(limit_) + " allowed; use a larger voxel size");
    }

    const Node& root_;
    const Compiler& compiler_;
    const CoordBBox& boxIS_;
    double limit_, leafBytes_, tileBytes_;
    std::atomic<double> bytes_{0.0};
};

class Walker {
public:
    Walker(const Node& root, Readers readers, const CoordBBox& boxIS, SparseWriter& out)
        : root_(root), readers_(std::move(readers)), boxIS_(boxIS), out_(out) {}

    void cell(const Coord& origin, int size) {
        const CoordBBox box(origin, origin.offsetBy(size - 1));
        if (!box.hasOverlap(boxIS_)) return;
        const Class c = root_.classify(box, readers_);
        if (c == Class::Outside) return;
        if (c == Class::Inside && boxIS_.isInside(box))
            return out_.fillInside(box, root_.sample(origin, readers_).color);
        if (size == kSmallestCell) {
            for (auto it = box.begin(); it; ++it) {
                if (!boxIS_.isInside(*it)) continue;
                const Sample s = root_.sample(*it, readers_);
                if (s.density > 0.0f) out_.set(*it, s.density, s.color);
            }
            return;
        }
        if (size == kLeafCell) out_.beginLeaf(origin);
        const int half = size / 2;
        for (int n = 0; n < 8; ++n)
            cell(origin.offsetBy(n & 1 ? half : 0, n & 2 ? half : 0, n & 4 ? half : 0), half);
        if (size == kLeafCell) out_.endLeaf();
    }

private:
    const Node& root_;
    Readers readers_;
    const CoordBBox& boxIS_;
    SparseWriter& out_;
};

}  // namespace

Volume sampleSolid(const Solid& model, const SampleSettings& settings) {
    const double h = settings.voxelSize;
    requireVoxelSize(h);
    const Frame frame{h, settings.filter};
    Compiler compiler(frame);
    // The model's depth (up to Solid::kMaxDepth) is the compiler's recursion: on a stack sized for it.
    const NodePtr root = onLargeStack(std::size_t(256) << 20,
                                      [&] { return compiler.compile(model, Affine(), 1.0, std::nullopt); });
    const CoordBBox boxIS = bandBoxIS(root->bounds(), h, settings.filter.radius + 1.0, settings.maxVoxels);

    Planner planner(*root, compiler, boxIS, compiler.anyColor(),
                    settings.maxMemoryBytes.value_or(defaultMemoryLimit()));
    const std::vector<Coord> cells = planner.topCells();

    Volume volume;
    walkTopCells(cells, compiler.anyColor(), "csg", volume, [&](SparseWriter& writer) {
        return [walker = Walker(*root, compiler.readers(), boxIS, writer)](const Coord& origin) mutable {
            walker.cell(origin, kTopCell);
        };
    });
    markSampled(volume, h, settings.filter);
    return volume;
}

}  // namespace volt::csg
