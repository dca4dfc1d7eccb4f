// shape = "polygon": vertices, at least 3 (a degenerate polygon is an error when it is made).
#include "render/Geometry.h"
#include "render/SceneKinds.h"

namespace volt {

std::shared_ptr<const ObjectMaker> polygonShape(const KindTable& t) {
    std::vector<Vec3> vertices = t.keys.vec3List("vertices");
    if (vertices.size() < 3) t.keys.failTable("a polygon needs 'vertices', at least 3 of them");
    return shapeMaker([vertices = std::move(vertices)](const Affine& m) {
        return std::make_unique<PolygonObject>(m, vertices);
    });
}

}  // namespace volt
