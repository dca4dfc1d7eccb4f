#include "csg/Solid.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace volt::csg {

namespace {
std::shared_ptr<Solid> make(Solid::Kind kind) {
    auto s = std::make_shared<Solid>();
    s->kind = kind;
    return s;
}

std::shared_ptr<Solid> above(Solid::Kind kind, std::vector<SolidPtr> children) {
    int depth = 0;
    for (const SolidPtr& c : children) depth = std::max(depth, c->depth);
    if (depth + 1 > Solid::kMaxDepth)
        throw std::invalid_argument("the model nests deeper than " + std::to_string(Solid::kMaxDepth) +
                                    " operations and transforms");
    double leaves = 0.0;
    for (const SolidPtr& c : children) leaves += c->leaves;
    if (leaves > Solid::kMaxLeaves)
        throw std::invalid_argument("the model would expand to " + std::to_string(static_cast<long long>(leaves)) +
                                    " primitives, more than 1000000 (a binding used twice counts twice: a loop of "
                                    "copies costs less)");
    auto s = make(kind);
    s->children = std::move(children);
    s->depth = depth + 1;
    s->leaves = leaves;
    return s;
}
}  // namespace

SolidPtr Solid::primitive(ShapePtr shape) {
    auto s = make(Kind::Shape);
    s->leaves = shape->evaluations();
    s->shape = std::move(shape);
    return s;
}

SolidPtr Solid::fromMesh(std::shared_ptr<const TriangleMesh> mesh, std::string path) {
    auto s = make(Kind::Mesh);
    s->mesh = std::move(mesh);
    s->path = std::move(path);
    return s;
}

SolidPtr Solid::fromVolume(std::shared_ptr<const Volume> volume, std::string path) {
    auto s = make(Kind::Volume);
    s->volume = std::move(volume);
    s->path = std::move(path);
    return s;
}

SolidPtr Solid::operation(Kind kind, std::vector<SolidPtr> operands) {
    return above(kind, std::move(operands));
}

SolidPtr Solid::transform(const Affine& toParent, double minScale, SolidPtr child) {
    auto s = above(Kind::Transform, {std::move(child)});
    s->toParent = toParent;
    s->minScale = minScale;
    return s;
}

SolidPtr Solid::colored(const openvdb::Vec3s& color, SolidPtr child) {
    auto s = above(Kind::Color, {std::move(child)});
    s->color = color;
    return s;
}

}  // namespace volt::csg
