// shape = "plane": point and normal.
#include "render/Geometry.h"
#include "render/SceneKinds.h"

namespace volt {

std::shared_ptr<const ObjectMaker> planeShape(const KindTable& t) {
    const Vec3 point = t.keys.vec3("point", Vec3(0.0)), normal = t.keys.vec3("normal", Vec3(0.0, 1.0, 0.0));
    if (normal.length() == 0.0) t.keys.failKey("normal", "normal must not be zero");
    return shapeMaker(
        [point, normal](const Affine& m) { return std::make_unique<PlaneObject>(m, point, normal); });
}

}  // namespace volt
