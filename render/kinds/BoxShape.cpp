// shape = "box": size, the full side lengths (one number for a cube).
#include "render/Geometry.h"
#include "render/SceneKinds.h"

namespace volt {

std::shared_ptr<const ObjectMaker> boxShape(const KindTable& t) {
    const Vec3 size = t.keys.vec3OrNumber("size", Vec3(1.0));
    if (!(size[0] > 0.0 && size[1] > 0.0 && size[2] > 0.0)) t.keys.failKey("size", "size must be positive");
    return shapeMaker([size](const Affine& m) { return std::make_unique<BoxObject>(m, size); });
}

}  // namespace volt
