// type = "point" (position, attenuated with distance) and "directional" (direction, the sun). The
// keys every light has - color, intensity, attenuation - are read by SceneFile.cpp.
#include "render/SceneKinds.h"

namespace volt {
namespace {

Light pointLight(TomlReader& r) {
    Light l;
    l.position = r.vec3("position", l.position);
    return l;
}

Light directionalLight(TomlReader& r) {
    Light l;
    l.type = Light::Type::Directional;
    l.direction = r.vec3("direction", l.direction);
    if (l.direction.length() == 0.0) r.failKey("direction", "direction must not be zero");
    l.direction.normalize();
    return l;
}

}  // namespace

const std::vector<LightKind>& lightKinds() {
    static const std::vector<LightKind> kinds{
        {{"point", {"position"}}, pointLight},               // the default
        {{"directional", {"direction"}}, directionalLight},  // the sun
    };
    return kinds;
}

}  // namespace volt
