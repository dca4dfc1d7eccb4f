// Parsing of the TOML scene file into a SceneDesc: the tables of the image, camera and render,
// and each light's and object's keys, its kind's by the kind (render/SceneKinds.h).
#include "render/SceneFile.h"
#include "render/SceneKinds.h"
#include "render/TomlReader.h"
#include "util/InputChecks.h"

#include <cmath>

namespace volt {
namespace fs = std::filesystem;

namespace {

void readImage(TomlReader r, ImageDesc& img) {
    img.width = r.integer("width", img.width);
    img.height = r.integer("height", img.height);
    img.samples = r.integer("samples", img.samples);
    img.adaptive = r.number("adaptive", img.adaptive);
    if (img.width < 1 || img.width > 65536) r.failKey("width", "width and height must be between 1 and 65536");
    if (img.height < 1 || img.height > 65536) r.failKey("height", "width and height must be between 1 and 65536");
    if (img.samples < 1 || img.samples > 4096) r.failKey("samples", "samples must be between 1 and 4096");
    if (img.adaptive < 0.0) r.failKey("adaptive", "adaptive must be a threshold of 0 or more");
    // The image, its 8-bit copy for the file and, adaptive, the first pass's colors and copy.
    const double bytesPerPixel = 3 * 4 + 4 + 3 * 4 + 3 + (img.adaptive > 0.0 ? 3 * 8 + 16 : 0);
    if (const std::string why = tooMuchMemory(bytesPerPixel * img.width * img.height); !why.empty())
        r.failTable("a " + std::to_string(img.width) + "x" + std::to_string(img.height) + " image " + why);
    r.finish();
}

void readCamera(TomlReader r, CameraDesc& cam) {
    const std::string type = r.choice("type", "perspective", {"perspective", "orthographic"});
    cam.type = type == "perspective" ? CameraDesc::Type::Perspective : CameraDesc::Type::Orthographic;
    cam.eye = r.vec3("eye", cam.eye);
    cam.lookAt = r.vec3("look_at", cam.lookAt);
    cam.up = r.vec3("up", cam.up);
    cam.fit = r.boolean("fit", cam.fit);
    cam.margin = r.number("margin", cam.margin);
    if (!(cam.margin >= 0.0 && cam.margin < 1.0)) r.failKey("margin", "margin must be at least 0 and below 1");
    const bool hasFov = r.has("fov"), hasHeight = r.has("height");
    cam.fovDegrees = r.number("fov", cam.fovDegrees);
    cam.height = r.number("height", cam.height);
    if (cam.type == CameraDesc::Type::Perspective && hasHeight)
        r.failTable("'height' is for orthographic cameras; a perspective camera takes 'fov'");
    if (cam.type == CameraDesc::Type::Orthographic && hasFov)
        r.failTable("'fov' is for perspective cameras; an orthographic camera takes 'height'");
    if (!(cam.fovDegrees > 0.0 && cam.fovDegrees < 180.0))
        r.failKey("fov", "fov must be between 0 and 180 degrees");
    if (!(cam.height > 0.0)) r.failKey("height", "height must be positive");
    const Vec3 forward = cam.lookAt - cam.eye;
    if (forward.length() == 0.0) r.failTable("eye and look_at are the same point");
    if (cam.up.length() == 0.0) r.failKey("up", "up must not be zero");
    if (forward.cross(cam.up).length() < 1e-9 * forward.length() * cam.up.length())
        r.failTable("up must not be parallel to the viewing direction");
    r.finish();
}

void readRender(TomlReader r, RenderDesc& desc) {
    desc.maxDepth = r.integer("max_depth", desc.maxDepth);
    if (desc.maxDepth < 0 || desc.maxDepth > 64) r.failKey("max_depth", "max_depth must be between 0 and 64");
    desc.background = r.color("background", desc.background);
    desc.ambient = r.color("ambient", desc.ambient);
    r.finish();
}

// The kind's own keys (render/kinds/LightKinds.cpp), then those of every light.
Light readLight(TomlReader r) {
    Light l = chooseKind(r, "type", lightKinds()).read(r);
    refuseOtherKindsKeys(r, "type", lightKinds());
    l.color = r.color("color", l.color);
    l.intensity = r.nonNegative("intensity", l.intensity);
    l.attenuation = r.vec3("attenuation", l.attenuation);
    if (l.attenuation[0] < 0 || l.attenuation[1] < 0 || l.attenuation[2] < 0 || l.attenuation.length() == 0.0)
        r.failKey("attenuation", "attenuation coefficients must be non-negative and not all zero");
    r.finish();
    return l;
}

Material readMaterial(TomlReader r) {
    Material m;
    m.color = r.color("color", m.color);
    if (r.has("ambient")) m.ambient = r.nonNegative("ambient", 0.0);
    m.diffuse = r.nonNegative("diffuse", m.diffuse);
    m.specular = r.nonNegative("specular", m.specular);
    m.shininess = r.nonNegative("shininess", m.shininess);
    m.reflection = r.nonNegative("reflection", m.reflection);
    m.transmission = r.nonNegative("transmission", m.transmission);
    m.ior = r.number("ior", m.ior);
    // Energy is conserved, and so the rays a camera ray spawns stay few (render/Renderer.cpp).
    if (m.reflection + m.transmission > 1.0)
        r.failTable("reflection and transmission must add up to at most 1");
    if (!(m.ior > 0.0)) r.failKey("ior", "ior must be positive");
    r.finish();
    return m;
}

TransformDesc readTransform(TomlReader r) {
    TransformDesc t;
    t.translate = r.vec3("translate", t.translate);
    t.rotateDegrees = r.vec3("rotate", t.rotateDegrees);
    t.scale = r.vec3OrNumber("scale", t.scale);
    if (t.scale[0] == 0.0 || t.scale[1] == 0.0 || t.scale[2] == 0.0) r.failKey("scale", "scale must not be zero");
    r.finish();
    return t;
}

// clip = [{ point = [x, y, z], normal = [x, y, z], cap = true }, ...]
std::vector<ClipPlane> readClip(TomlReader& r, const toml::node& n, const std::string& file) {
    const toml::array* planes = n.as_array();
    if (!planes) r.fail(n, "clip must be a list of { point = [x, y, z], normal = [x, y, z] }");
    std::vector<ClipPlane> out;
    for (const toml::node& e : *planes) {
        if (!e.is_table()) r.fail(e, "each clip plane is { point = [x, y, z], normal = [x, y, z] }");
        TomlReader plane(*e.as_table(), file, "clip");
        ClipPlane c{plane.vec3("point", Vec3(0.0)), plane.vec3("normal", Vec3(0.0)),
                    plane.boolean("cap", true)};
        if (c.normal.length() == 0.0) plane.failTable("a clip plane needs a nonzero normal");
        plane.finish();
        out.push_back(c);
    }
    return out;
}

// The keys every object has, then its kind's (render/SceneKinds.h).
ObjectDesc readObject(TomlReader r, const fs::path& sceneDir, const std::string& file,
                      const toml::table& table) {
    ObjectDesc o;
    o.where = TomlReader::where(file, table.source());
    o.name = r.string("name", "");
    const bool hasShape = r.has("shape"), hasVolume = r.has("volume");
    const std::vector<ObjectKind>& kinds = hasShape ? shapeKinds() : volumeModes();
    if (hasShape == hasVolume) {
        std::string shapes;
        for (const ObjectKind& k : shapeKinds()) shapes += (shapes.empty() ? "" : ", ") + std::string(k.name);
        r.failTable("needs either 'shape' (" + shapes + ") or 'volume' (a .vdb file)");
    }
    const KindTable keys{r, sceneDir, o};
    const char* family = hasShape ? "shape" : "mode";
    if (hasShape) {
        if (r.has("clip")) r.fail(*r.node("clip"), "'clip' cuts volumes; a shape is not cut");
    } else {
        o.volumePath = existingFile(keys, "volume");
        o.interpolation = r.choice("interpolation", "trilinear", {"nearest", "trilinear"}) == "nearest"
                              ? Interpolation::Nearest
                              : Interpolation::Trilinear;
        if (const toml::node* c = r.node("clip")) o.clip = readClip(r, *c, file);
    }
    const ObjectKind& kind = chooseKind(r, family, kinds);
    o.kind = kind.name;
    o.maker = kind.read(keys);
    refuseOtherKindsKeys(r, family, kinds);
    if (const toml::table* t = r.table("transform"))
        o.transform = readTransform(TomlReader(*t, file, "transform"));
    if (const toml::table* m = r.table("material"))
        o.material = readMaterial(TomlReader(*m, file, "material"));
    o.effects.castShadows = r.boolean("cast_shadows", o.effects.castShadows);
    o.effects.receiveShadows = r.boolean("receive_shadows", o.effects.receiveShadows);
    o.effects.visible = r.boolean("visible", o.effects.visible);
    o.effects.visibleInReflections = r.boolean("visible_in_reflections", o.effects.visibleInReflections);
    if (r.has("fit")) o.fit = r.boolean("fit", true);
    r.finish();
    return o;
}

// [[light]] and [[object]] are arrays of tables; each element is read with its own reader.
template <typename Fn>
void forEachTable(TomlReader& top, const char* key, const std::string& file, Fn fn) {
    const toml::node* n = top.node(key);
    if (!n) return;
    const toml::array* a = n->as_array();
    if (!a) top.fail(*n, std::string("'") + key + "' must be written as [[" + key + "]] tables");
    for (const toml::node& e : *a) {
        if (!e.is_table()) top.fail(e, std::string("each '") + key + "' must be a table");
        fn(*e.as_table(), TomlReader(*e.as_table(), file, std::string("[[") + key + "]]"));
    }
}

}  // namespace

SceneDesc readSceneDesc(const toml::table& root, const fs::path& path) {
    const std::string file = path.string();
    SceneDesc scene;
    scene.file = path;
    const fs::path dir = path.parent_path();
    TomlReader top(root, file, "scene:");
    if (const toml::table* t = top.table("image")) readImage(TomlReader(*t, file, "[image]"), scene.image);
    if (const toml::table* t = top.table("camera"))
        readCamera(TomlReader(*t, file, "[camera]"), scene.camera);
    else
        top.failTable("needs a [camera] table");
    if (const toml::table* t = top.table("render"))
        readRender(TomlReader(*t, file, "[render]"), scene.render);
    forEachTable(top, "light", file,
                 [&](const toml::table&, TomlReader r) { scene.lights.push_back(readLight(std::move(r))); });
    forEachTable(top, "object", file, [&](const toml::table& t, TomlReader r) {
        scene.objects.push_back(readObject(std::move(r), dir, file, t));
    });
    top.finish();
    if (scene.objects.empty()) top.failTable("has no [[object]]");
    return scene;
}

}  // namespace volt
