// Wavefront OBJ and MTL, read by Volt itself so that materials, per-corner texture coordinates
// and line numbers in errors are kept.
#include "voxelize/MeshReader.h"

#include <charconv>
#include <fstream>
#include <map>
#include <sstream>

namespace volt {
namespace fs = std::filesystem;

namespace {

class LineError {
public:
    LineError(const fs::path& file, int line) : file_(file.string()), line_(line) {}
    [[noreturn]] void operator()(const std::string& what) const {
        throw MeshError(file_ + ":" + std::to_string(line_) + ": " + what);
    }

private:
    std::string file_;
    int line_;
};

// Calls fn(key, rest of the line, fail) for every line with a keyword; comments are skipped.
template <typename Fn>
void forEachLine(std::istream& in, const fs::path& path, Fn fn) {
    std::string line;
    int lineNo = 0;
    while (std::getline(in, line)) {
        ++lineNo;
        const LineError fail(path, lineNo);
        std::istringstream ls(line);
        std::string key;
        if (!(ls >> key) || key[0] == '#') continue;
        fn(key, ls, fail);
    }
}

double number(std::istringstream& in, const LineError& fail, const char* what) {
    std::string word;
    if (!(in >> word)) fail(std::string("missing ") + what);
    double v = 0.0;
    const auto [end, ec] = std::from_chars(word.data(), word.data() + word.size(), v);
    if (ec != std::errc() || end != word.data() + word.size()) fail("'" + word + "' is not a number");
    return v;
}

void readMtl(const fs::path& path, std::map<std::string, int>& names, std::vector<MeshMaterial>& materials,
             std::map<fs::path, std::shared_ptr<const Texture>>& textures) {
    std::ifstream in(path);
    if (!in) throw MeshError(path.string() + ": cannot read the material library");
    int current = -1;
    forEachLine(in, path, [&](const std::string& key, std::istringstream& ls, const LineError& fail) {
        if (key == "newmtl") {
            std::string name;
            std::getline(ls >> std::ws, name);
            current = static_cast<int>(materials.size());
            materials.emplace_back();
            names[name] = current;
        } else if (key == "Kd" && current >= 0) {
            // Kd is linear reflectance, as Blender and glTF take it.
            for (int c = 0; c < 3; ++c) materials[current].baseColor[c] = static_cast<float>(number(ls, fail, "Kd value"));
        } else if (key == "map_Kd" && current >= 0) {
            std::string file;
            std::getline(ls >> std::ws, file);
            // Options such as "-s 1 1 1" may precede the name; the name is the last word.
            if (auto space = file.find_last_of(" \t"); space != std::string::npos) file = file.substr(space + 1);
            const fs::path texPath = path.parent_path() / file;
            auto& tex = textures[texPath];
            if (!tex) tex = loadTexture(texPath);
            materials[current].texture = tex;
        }
    });
}

}  // namespace

TriangleMesh readObj(const fs::path& path) {
    std::ifstream in(path);
    if (!in) throw MeshError(path.string() + ": cannot read the file");
    TriangleMesh mesh;
    std::vector<openvdb::Vec2f> texcoords;
    std::vector<openvdb::Vec3s> vertexColors;
    std::map<std::string, int> materialNames;
    std::map<fs::path, std::shared_ptr<const Texture>> textures;
    bool anyColor = false, anyUv = false;
    int material = -1;
    forEachLine(in, path, [&](const std::string& key, std::istringstream& ls, const LineError& fail) {
        if (key == "v") {
            openvdb::Vec3d p;
            for (int a = 0; a < 3; ++a) p[a] = number(ls, fail, "coordinate");
            if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
                fail("a vertex coordinate is not a finite number");
            mesh.positions.push_back(p);
            openvdb::Vec3s c(1.0f);
            if (ls >> std::ws && !ls.eof()) {  // "v x y z r g b": colors in [0, 1], linear
                for (int a = 0; a < 3; ++a) c[a] = static_cast<float>(number(ls, fail, "color component"));
                anyColor = true;
            }
            vertexColors.push_back(c);
        } else if (key == "vt") {
            const double u = number(ls, fail, "u"), v = number(ls, fail, "v");
            texcoords.emplace_back(static_cast<float>(u), static_cast<float>(1.0 - v));  // OBJ's v points up
        } else if (key == "f") {
            std::vector<std::pair<long, long>> corners;  // vertex index, texcoord index (or -1)
            std::string word;
            while (ls >> word) {
                long idx[2] = {0, 0};
                const char* s = word.c_str();
                for (int part = 0; part < 2 && *s; ++part) {
                    if (*s == '/') {
                        ++s;
                        if (part == 0) fail("a face corner has no vertex index");
                        continue;
                    }
                    char* end;
                    idx[part] = std::strtol(s, &end, 10);
                    if (end == s) fail("'" + word + "' is not a face corner");
                    s = end;
                    if (*s == '/') ++s;
                }
                const long nv = static_cast<long>(mesh.positions.size()), nt = static_cast<long>(texcoords.size());
                const long v = idx[0] < 0 ? nv + idx[0] : idx[0] - 1;
                if (idx[0] == 0 || v < 0 || v >= nv)
                    fail("face refers to vertex " + std::to_string(idx[0]) + " of " + std::to_string(nv));
                long t = -1;
                if (idx[1] != 0) {
                    t = idx[1] < 0 ? nt + idx[1] : idx[1] - 1;
                    if (t < 0 || t >= nt) fail("face refers to texture coordinate " + std::to_string(idx[1]) + " of " + std::to_string(nt));
                    anyUv = true;
                }
                corners.emplace_back(v, t);
            }
            if (corners.size() < 3) fail("a face needs at least 3 corners");
            for (std::size_t k = 1; k + 1 < corners.size(); ++k) {  // a fan over the polygon
                const std::pair<long, long> tri[3] = {corners[0], corners[k], corners[k + 1]};
                mesh.triangles.emplace_back(tri[0].first, tri[1].first, tri[2].first);
                for (const auto& [v, t] : tri) {
                    mesh.colors.push_back(vertexColors[v]);
                    mesh.uvs.push_back(t >= 0 ? texcoords[t] : openvdb::Vec2f(0.0f));
                }
                mesh.materialOfTriangle.push_back(material);
            }
        } else if (key == "mtllib") {
            std::string file;
            std::getline(ls >> std::ws, file);
            readMtl(path.parent_path() / file, materialNames, mesh.materials, textures);
        } else if (key == "usemtl") {
            std::string name;
            std::getline(ls >> std::ws, name);
            const auto it = materialNames.find(name);
            material = it == materialNames.end() ? -1 : it->second;
        }
    });
    if (!anyColor) mesh.colors.clear();
    if (!anyUv) mesh.uvs.clear();
    if (mesh.materials.empty()) mesh.materialOfTriangle.clear();
    return mesh;
}

}  // namespace volt
