// shape = "sphere": radius.
#include "render/Geometry.h"
#include "render/SceneKinds.h"

namespace volt {

std::shared_ptr<const ObjectMaker> sphereShape(const KindTable& t) {
    const double radius = t.keys.number("radius", 1.0);
    if (!(radius > 0.0)) t.keys.failKey("radius", "radius must be positive");
    return shapeMaker([radius](const Affine& m) { return std::make_unique<SphereObject>(m, radius); });
}

}  // namespace volt
