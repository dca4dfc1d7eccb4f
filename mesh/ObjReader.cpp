// Wavefront OBJ and MTL, read by Volt itself so that materials, per-corner texture coordinates
// and line numbers in errors are kept.
#include "mesh/MeshReader.h"
#include "util/WholeFile.h"

#include "util/InputChecks.h"
#include "util/Progress.h"

#include <charconv>
#include <cmath>
#include <map>
#include <string_view>

namespace volt {
namespace fs = std::filesystem;

namespace {

class LineError {
public:
    LineError(const fs::path& file, int line) : file_(file.string()), line_(line) {}
    [[noreturn]] void operator()(const std::string& what) const { throw MeshError(where() + ": " + what); }
    std::string where() const { return file_ + ":" + std::to_string(line_); }

private:
    std::string file_;
    int line_;
};

// One line's words, read in place.
class Words {
public:
    Words(std::string_view line, const LineError& fail) : rest_(line), fail_(fail) {}
    std::string_view next() {
        std::size_t b = 0;
        while (b < rest_.size() && isSpace(rest_[b])) ++b;
        std::size_t e = b;
        while (e < rest_.size() && !isSpace(rest_[e])) ++e;
        const std::string_view w = rest_.substr(b, e - b);
        rest_.remove_prefix(e);
        return w;
    }
    bool empty() {
        while (!rest_.empty() && isSpace(rest_.front())) rest_.remove_prefix(1);
        return rest_.empty();
    }
    // The rest of the line, trimmed: a name that may hold spaces.
    std::string rest() {
        empty();
        while (!rest_.empty() && isSpace(rest_.back())) rest_.remove_suffix(1);
        return std::string(rest_);
    }
    double number(const char* what) {
        const std::string_view w = next();
        if (w.empty()) fail_(std::string("missing ") + what);
        double v = 0.0;
        const auto [end, ec] = std::from_chars(w.data() + (w[0] == '+'), w.data() + w.size(), v);
        if (ec != std::errc() || end != w.data() + w.size()) fail_(printable(w) + " is not a number");
        if (!std::isfinite(v)) fail_(printable(w) + " is not a finite number");
        return v;
    }
    const LineError& fail() const { return fail_; }
    /// Refuses more words on the line.
    void end(const char* what) {
        if (!empty()) fail_(printable(next()) + " after " + what + " (the line has more than it takes)");
    }

private:
    static bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\r'; }
    std::string_view rest_;
    const LineError& fail_;
};

// Calls fn(key, words) for every line with a keyword; comments are skipped.
template <typename Fn>
void forEachLine(const fs::path& path, const char* what, Fn fn) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) throw MeshError(path.string() + ": cannot read " + what);
    const std::string text = readWholeFile(path, raiseMeshError);
    int lineNo = 0;
    for (std::size_t start = 0; start < text.size();) {
        std::size_t end = text.find('\n', start);
        if (end == std::string::npos) end = text.size();
        ++lineNo;
        const LineError fail(path, lineNo);
        Words words(std::string_view(text).substr(start, end - start), fail);
        const std::string_view key = words.next();
        if (!key.empty() && key[0] != '#') fn(key, words);
        start = end + 1;
    }
}

void readMtl(const fs::path& path, std::map<std::string, int>& names, std::vector<MeshMaterial>& materials,
             std::map<fs::path, std::shared_ptr<const Texture>>& textures, const MeshReadOptions& options) {
    int current = -1;
    forEachLine(path, "the material library", [&](std::string_view key, Words& words) {
        if (key == "newmtl") {
            const std::string name = words.rest();
            current = static_cast<int>(materials.size());
            materials.emplace_back();
            names[name] = current;
        } else if (key == "Kd" && current >= 0) {
            // Kd is linear reflectance, as Blender and glTF take it; "Kd r" is a grey.
            openvdb::Vec3s kd(static_cast<float>(words.number("Kd value")));
            if (!words.empty())
                for (int c = 1; c < 3; ++c) kd[c] = static_cast<float>(words.number("Kd value"));
            for (int c = 0; c < 3; ++c)
                if (!(kd[c] >= 0.0f && kd[c] <= 1.0f)) words.fail()("a Kd value must be in [0, 1]");
            words.end("Kd");
            materials[current].baseColor = kd;
        } else if (key == "map_Kd" && current >= 0 && options.textures) {
            std::string file = words.rest();
            // Options such as "-s 1 1 1" may precede the name; the name is the last word.
            if (auto space = file.find_last_of(" \t"); space != std::string::npos)
                file = file.substr(space + 1);
            const fs::path texPath = texturePath(path.parent_path(), file);
            auto [it, added] = textures.try_emplace(texPath);
            if (added) it->second = loadTextureOrWarn(texPath, words.fail().where());
            materials[current].texture = it->second;
        }
    });
}

}  // namespace

TriangleMesh readObj(const fs::path& path, const MeshReadOptions& options) {
    TriangleMesh mesh;
    std::vector<openvdb::Vec2f> texcoords;
    std::vector<openvdb::Vec3s> vertexColors;
    std::map<std::string, int> materialNames;
    std::map<fs::path, std::shared_ptr<const Texture>> textures;
    bool anyColor = false, anyUv = false;
    std::size_t normals = 0;  // "vn" lines so far
    int material = -1;
    std::vector<std::pair<long, long>> corners;  // of a face: vertex index, texcoord index (or -1)
    forEachLine(path, "the file", [&](std::string_view key, Words& words) {
        const LineError& fail = words.fail();
        if (key == "v") {
            // "v x y z", "v x y z w" (a weight, which polygons ignore) or "v x y z r g b" (colors
            // in [0, 1], linear).
            double n[6];
            int count = 0;
            while (count < 6 && !words.empty()) n[count++] = words.number("vertex value");
            words.end("a vertex's x y z and r g b");
            if (count != 3 && count != 4 && count != 6)
                fail("a vertex is 'v x y z', 'v x y z w' or 'v x y z r g b', not " + std::to_string(count) +
                     " numbers");
            if (count == 4 && !(n[3] > 0.0)) fail("a vertex weight must be positive");
            mesh.positions.emplace_back(n[0], n[1], n[2]);
            openvdb::Vec3s c(1.0f);
            if (count == 6) {
                for (int a = 0; a < 3; ++a) {
                    if (!(n[3 + a] >= 0.0 && n[3 + a] <= 1.0)) fail("a vertex color component must be in [0, 1]");
                    c[a] = static_cast<float>(n[3 + a]);
                }
                anyColor = true;
            }
            vertexColors.push_back(c);
        } else if (key == "vn") {
            // Volt computes its own normals, but a face may refer to these: they are counted.
            for (int a = 0; a < 3; ++a) words.number("normal component");
            words.end("a normal's x y z");
            ++normals;
        } else if (key == "vt") {
            const double u = words.number("u"), v = words.empty() ? 0.0 : words.number("v");
            if (!words.empty()) words.number("w");
            words.end("a texture coordinate's u v w");
            texcoords.emplace_back(static_cast<float>(u), static_cast<float>(1.0 - v));  // OBJ's v points up
        } else if (key == "f" || key == "l" || key == "p") {
            // A face's corners, or a line's or points' (which Volt does not draw, but whose
            // indices must name what the file holds).
            const char* element = key == "f" ? "face" : key == "l" ? "line" : "point";
            corners.clear();
            for (std::string_view word = words.next(); !word.empty(); word = words.next()) {
                // v, v/vt, v//vn or v/vt/vn; each index 1-based, or negative from the end.
                long idx[3] = {0, 0, 0};
                const char *s = word.data(), *stop = s + word.size();
                for (int part = 0; part < 3 && s < stop; ++part) {
                    if (*s == '/') {
                        ++s;
                        if (part == 0) fail("a " + std::string(element) + " corner has no vertex index");
                        continue;
                    }
                    const auto [end, ec] = std::from_chars(s, stop, idx[part]);
                    if (ec != std::errc() || (end < stop && (*end != '/' || part == 2)) || (end + 1 == stop && *end == '/'))
                        fail(printable(word) + " is not a " + element + " corner");
                    s = end;
                    if (s < stop) ++s;
                }
                if (s < stop || idx[0] == 0) fail(printable(word) + " is not a " + element + " corner");
                auto index = [&](long i, std::size_t count, const char* what) {
                    const long n = static_cast<long>(count), at = i < 0 ? n + i : i - 1;
                    if (at < 0 || at >= n)
                        fail(std::string(element) + " refers to " + what + " " + std::to_string(i) + " of " +
                             std::to_string(n));
                    return at;
                };
                const long v = index(idx[0], mesh.positions.size(), "vertex");
                long t = -1;
                if (idx[1] != 0) t = index(idx[1], texcoords.size(), "texture coordinate");
                if (idx[2] != 0) index(idx[2], normals, "normal");
                corners.emplace_back(v, t);
            }
            if (key != "f") return;
            for (const auto& [v, t] : corners) anyUv |= t >= 0;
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
            const std::string file = words.rest();
            std::error_code ec;
            // As with a missing texture, the shape is still worth having.
            if (!fs::is_regular_file(path.parent_path() / file, ec))
                notice(words.fail().where() + ": cannot read the material library " + printable(file) +
                       "; reading the shape without it");
            else
                readMtl(path.parent_path() / file, materialNames, mesh.materials, textures, options);
        } else if (key == "usemtl") {
            const auto it = materialNames.find(words.rest());
            material = it == materialNames.end() ? -1 : it->second;
        }
    });
    if (!anyColor) mesh.colors.clear();
    if (!anyUv) mesh.uvs.clear();
    if (mesh.materials.empty()) mesh.materialOfTriangle.clear();
    return mesh;
}

}  // namespace volt
