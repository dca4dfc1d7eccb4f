// Parsing of the TOML scene file into a SceneDesc.
#include "render/SceneDesc.h"
#include "render/TomlReader.h"
#include "volume/InputChecks.h"

#include <cmath>

namespace volt {
namespace fs = std::filesystem;

namespace {

void readImage(TomlReader r, ImageDesc& img) {
    img.width = r.integer("width", img.width);
    img.height = r.integer("height", img.height);
    img.samples = r.integer("samples", img.samples);
    img.adaptive = r.number("adaptive", img.adaptive);
    if (img.width < 1 || img.height < 1 || img.width > 65536 || img.height > 65536)
        r.failTable("width and height must be between 1 and 65536");
    if (img.samples < 1 || img.samples > 4096) r.failTable("samples must be between 1 and 4096");
    if (img.adaptive < 0.0) r.failTable("adaptive must be a threshold of 0 or more");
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
    const bool hasFov = r.has("fov"), hasHeight = r.has("height");
    cam.fovDegrees = r.number("fov", cam.fovDegrees);
    cam.height = r.number("height", cam.height);
    if (cam.type == CameraDesc::Type::Perspective && hasHeight)
        r.failTable("'height' is for orthographic cameras; a perspective camera takes 'fov'");
    if (cam.type == CameraDesc::Type::Orthographic && hasFov)
        r.failTable("'fov' is for perspective cameras; an orthographic camera takes 'height'");
    if (!(cam.fovDegrees > 0.0 && cam.fovDegrees < 180.0)) r.failTable("fov must be between 0 and 180 degrees");
    if (!(cam.height > 0.0)) r.failTable("height must be positive");
    const Vec3 forward = cam.lookAt - cam.eye;
    if (forward.length() == 0.0) r.failTable("eye and look_at are the same point");
    if (cam.up.length() == 0.0) r.failTable("up must not be zero");
    if (forward.cross(cam.up).length() < 1e-9 * forward.length() * cam.up.length())
        r.failTable("up must not be parallel to the viewing direction");
    r.finish();
}

void readRender(TomlReader r, RenderDesc& desc) {
    desc.maxDepth = r.integer("max_depth", desc.maxDepth);
    if (desc.maxDepth < 0 || desc.maxDepth > 64) r.failTable("max_depth must be between 0 and 64");
    desc.background = r.vec3OrNumber("background", desc.background);
    desc.ambient = r.vec3OrNumber("ambient", desc.ambient);
    r.finish();
}

LightDesc readLight(TomlReader r) {
    LightDesc l;
    const std::string type = r.choice("type", "point", {"point", "directional"});
    l.type = type == "point" ? LightDesc::Type::Point : LightDesc::Type::Directional;
    const bool hasPosition = r.has("position"), hasDirection = r.has("direction");
    l.position = r.vec3("position", l.position);
    l.direction = r.vec3("direction", l.direction);
    l.color = r.vec3OrNumber("color", l.color);
    l.intensity = r.number("intensity", l.intensity);
    l.attenuation = r.vec3("attenuation", l.attenuation);
    if (l.type == LightDesc::Type::Point && hasDirection) r.failTable("a point light takes 'position', not 'direction'");
    if (l.type == LightDesc::Type::Directional && hasPosition)
        r.failTable("a directional light takes 'direction', not 'position'");
    if (l.direction.length() == 0.0) r.failTable("direction must not be zero");
    l.direction.normalize();
    if (l.attenuation[0] < 0 || l.attenuation[1] < 0 || l.attenuation[2] < 0 || l.attenuation.length() == 0.0)
        r.failTable("attenuation coefficients must be non-negative and not all zero");
    r.finish();
    return l;
}

Material readMaterial(TomlReader r) {
    Material m;
    m.color = r.vec3OrNumber("color", m.color);
    m.ambient = r.number("ambient", m.ambient);
    m.diffuse = r.number("diffuse", m.diffuse);
    m.specular = r.number("specular", m.specular);
    m.shininess = r.number("shininess", m.shininess);
    m.reflection = r.number("reflection", m.reflection);
    m.transmission = r.number("transmission", m.transmission);
    m.ior = r.number("ior", m.ior);
    for (double k : {m.diffuse, m.specular, m.reflection, m.transmission})
        if (k < 0.0) r.failTable("material coefficients must not be negative");
    // Energy is conserved, and so the rays a camera ray spawns stay few (render/Renderer.cpp).
    if (m.reflection + m.transmission > 1.0) r.failTable("reflection and transmission must add up to at most 1");
    if (!(m.ior > 0.0)) r.failTable("ior must be positive");
    r.finish();
    return m;
}

TransformDesc readTransform(TomlReader r) {
    TransformDesc t;
    t.translate = r.vec3("translate", t.translate);
    t.rotateDegrees = r.vec3("rotate", t.rotateDegrees);
    t.scale = r.vec3OrNumber("scale", t.scale);
    if (t.scale[0] == 0.0 || t.scale[1] == 0.0 || t.scale[2] == 0.0) r.failTable("scale must not be zero");
    r.finish();
    return t;
}

// clip = [{ point = [x, y, z], normal = [x, y, z] }, ...]
std::vector<ClipPlane> readClip(TomlReader& r, const toml::node& n, const std::string& file) {
    const toml::array* planes = n.as_array();
    if (!planes) r.fail(n, "clip must be a list of { point = [x, y, z], normal = [x, y, z] }");
    std::vector<ClipPlane> out;
    for (const toml::node& e : *planes) {
        if (!e.is_table()) r.fail(e, "each clip plane is { point = [x, y, z], normal = [x, y, z] }");
        TomlReader plane(*e.as_table(), file, "clip");
        ClipPlane c{plane.vec3("point", Vec3(0.0)), plane.vec3("normal", Vec3(0.0))};
        if (c.normal.length() == 0.0) plane.failTable("a clip plane needs a nonzero normal");
        plane.finish();
        out.push_back(c);
    }
    return out;
}

// transfer = [[value, r, g, b, alpha], ...] or the path of a file of such lines.
TransferFunction readTransfer(TomlReader& r, const toml::node& n, const fs::path& dir) {
    if (const auto* path = n.as_string()) {
        const fs::path file = dir / path->get();
        std::error_code ec;
        if (!fs::is_regular_file(file, ec)) r.fail(n, "no such transfer function file '" + file.string() + "'");
        try {
            return TransferFunction::load(file);
        } catch (const std::exception& e) {
            r.fail(n, e.what());
        }
    }
    const toml::array* rows = n.as_array();
    if (!rows) r.fail(n, "transfer must be [[value, r, g, b, alpha], ...] or the path of a file");
    std::vector<TransferPoint> points;
    for (const toml::node& row : *rows) {
        const toml::array* a = row.as_array();
        double v[5];
        bool ok = a && a->size() == 5;
        for (std::size_t i = 0; ok && i < 5; ++i) {
            const auto x = (*a)[i].value<double>();
            ok = x.has_value();
            if (ok) v[i] = *x;
        }
        if (!ok) r.fail(row, "each transfer point is [value, r, g, b, alpha]");
        points.push_back({v[0], Vec3(v[1], v[2], v[3]), v[4]});
    }
    try {
        return TransferFunction(std::move(points));
    } catch (const std::exception& e) {
        r.fail(n, e.what());
    }
}

ObjectDesc readObject(TomlReader r, const fs::path& sceneDir, const std::string& file, const toml::table& table) {
    ObjectDesc o;
    o.where = TomlReader::where(file, table.source());
    o.name = r.string("name", "");
    const bool hasShape = r.has("shape"), hasVolume = r.has("volume");
    if (hasShape == hasVolume) r.failTable("needs either 'shape' (sphere, plane, polygon, box, mesh) or 'volume' (a .vdb file)");
    auto existing = [&](const char* key) {
        const fs::path p = sceneDir / *r.optionalString(key);
        std::error_code ec;
        if (!fs::is_regular_file(p, ec)) r.fail(*r.node(key), std::string(key) + " file '" + p.string() + "' does not exist");
        return p;
    };
    if (hasShape) {
        const std::string shape = r.choice("shape", "sphere", {"sphere", "plane", "polygon", "box", "mesh"});
        if (r.has("clip")) r.fail(*r.node("clip"), "'clip' cuts volumes; a shape is not cut");
        ShapeDesc& s = o.shape;
        if (shape == "sphere") {
            s.kind = ShapeDesc::Kind::Sphere;
            s.radius = r.number("radius", s.radius);
            if (!(s.radius > 0.0)) r.failTable("radius must be positive");
        } else if (shape == "plane") {
            s.kind = ShapeDesc::Kind::Plane;
            s.point = r.vec3("point", s.point);
            s.normal = r.vec3("normal", s.normal);
            if (s.normal.length() == 0.0) r.failTable("normal must not be zero");
        } else if (shape == "polygon") {
            s.kind = ShapeDesc::Kind::Polygon;
            s.vertices = r.vec3List("vertices");
            if (s.vertices.size() < 3) r.failTable("a polygon needs 'vertices', at least 3 of them");
        } else if (shape == "box") {
            s.kind = ShapeDesc::Kind::Box;
            s.size = r.vec3OrNumber("size", s.size);
            if (!(s.size[0] > 0.0 && s.size[1] > 0.0 && s.size[2] > 0.0)) r.failTable("size must be positive");
        } else {
            s.kind = ShapeDesc::Kind::Mesh;
            if (!r.has("mesh")) r.failTable("a mesh needs 'mesh' (a path to an OBJ, PLY, STL, OFF or glTF file)");
            s.meshPath = existing("mesh");
        }
    } else {
        o.volumePath = existing("volume");
        o.mode = r.choice("mode", "isosurface", {"isosurface", "mip", "minip", "average", "composite"});
        const bool surface = o.mode == "isosurface";
        for (const char* key : {"isovalue", "method"})
            if (!surface && r.has(key)) r.fail(*r.node(key), std::string("'") + key + "' is for mode = \"isosurface\"");
        for (const char* key : {"transfer", "shading", "step"})
            if (surface && r.has(key)) r.fail(*r.node(key), std::string("'") + key + "' is for the projections (mip, minip, average, composite)");
        if (o.mode != "composite" && (r.has("shading") || r.has("step")))
            r.fail(*r.node(r.has("shading") ? "shading" : "step"), "'shading' and 'step' are for mode = \"composite\"");
        o.isovalue = r.optionalNumber("isovalue");
        const bool hasMethod = r.has("method");
        const std::string interpolation = r.choice("interpolation", "trilinear", {"nearest", "trilinear"});
        const std::string method = r.choice("method", "bisection", {"bisection", "analytic"});
        if (interpolation == "nearest" && hasMethod)
            r.fail(*r.node("method"), "'method' is for trilinear interpolation; nearest takes the first voxel beyond the isovalue");
        o.method = interpolation == "nearest" ? IsoMethod::Nearest : method == "analytic" ? IsoMethod::Analytic : IsoMethod::Bisection;
        o.shaded = r.choice("shading", "none", {"none", "gradient"}) == "gradient";
        o.stepVoxels = r.number("step", o.stepVoxels);
        if (!(o.stepVoxels > 0.0)) r.failTable("step must be positive (voxels)");
        if (const toml::node* t = r.node("transfer")) o.transfer = readTransfer(r, *t, sceneDir);
        if (const toml::node* c = r.node("clip")) o.clip = readClip(r, *c, file);
    }
    if (const toml::table* t = r.table("transform")) o.transform = readTransform(TomlReader(*t, file, "transform"));
    if (const toml::table* m = r.table("material")) o.material = readMaterial(TomlReader(*m, file, "material"));
    o.effects.castShadows = r.boolean("cast_shadows", o.effects.castShadows);
    o.effects.receiveShadows = r.boolean("receive_shadows", o.effects.receiveShadows);
    o.effects.visible = r.boolean("visible", o.effects.visible);
    o.effects.visibleInReflections = r.boolean("visible_in_reflections", o.effects.visibleInReflections);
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

SceneDesc loadSceneDesc(const fs::path& path) {
    const std::string file = path.string();
    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) throw SceneError(file + ": no such scene file");
    toml::table root;
    try {
        root = toml::parse_file(file);
    } catch (const toml::parse_error& e) {
        throw SceneError(TomlReader::where(file, e.source()) + std::string(e.description()));
    }
    SceneDesc scene;
    scene.file = path;
    const fs::path dir = path.parent_path();
    TomlReader top(root, file, "scene:");
    if (const toml::table* t = top.table("image")) readImage(TomlReader(*t, file, "[image]"), scene.image);
    if (const toml::table* t = top.table("camera")) readCamera(TomlReader(*t, file, "[camera]"), scene.camera);
    else top.failTable("needs a [camera] table");
    if (const toml::table* t = top.table("render")) readRender(TomlReader(*t, file, "[render]"), scene.render);
    forEachTable(top, "light", file, [&](const toml::table&, TomlReader r) { scene.lights.push_back(readLight(std::move(r))); });
    forEachTable(top, "object", file, [&](const toml::table& t, TomlReader r) {
        scene.objects.push_back(readObject(std::move(r), dir, file, t));
    });
    top.finish();
    if (scene.objects.empty()) top.failTable("has no [[object]]");
    return scene;
}

}  // namespace volt
