#include "csg/Solid.h"

namespace volt::csg {

namespace {
std::shared_ptr<Solid> make(Solid::Kind kind) {
    auto s = std::make_shared<Solid>();
    s->kind = kind;
    return s;
}
}  // namespace

SolidPtr Solid::primitive(ShapePtr shape) {
    auto s = make(Kind::Shape);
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
    auto s = make(kind);
    s->children = std::move(operands);
    return s;
}

SolidPtr Solid::transform(const Affine& toParent, double minScale, SolidPtr child) {
    auto s = make(Kind::Transform);
    s->toParent = toParent;
    s->minScale = minScale;
    s->children = {std::move(child)};
    return s;
}

SolidPtr Solid::colored(const openvdb::Vec3s& color, SolidPtr child) {
    auto s = make(Kind::Color);
    s->color = color;
    s->children = {std::move(child)};
    return s;
}

}  // namespace volt::csg
