// PLY (ASCII and binary, either byte order), read by Volt itself: every count in the header is
// checked against the bytes that follow before anything is allocated, and errors name the place.
// Vertices take x, y, z and, where present, red, green, blue (bytes as sRGB, floats as linear);
// faces take their vertex_indices (or vertex_index) list; other elements and properties are
// skipped.
#include "mesh/MeshReader.h"
#include "util/WholeFile.h"

#include "util/ColorSpace.h"
#include "util/InputChecks.h"
#include "util/Progress.h"
#include "util/Suggest.h"
#include "util/TextCursor.h"

#include <bit>
#include <cmath>
#include <cstring>
#include <optional>
#include <string>
#include <vector>

namespace volt {
namespace fs = std::filesystem;

namespace {

enum class Format { Ascii, Little, Big };

struct ScalarKind {
    const char* names[2];
    int bytes;
    bool integer, isSigned;
};
constexpr ScalarKind kKinds[] = {
    {{"char", "int8"}, 1, true, true},      {{"uchar", "uint8"}, 1, true, false},
    {{"short", "int16"}, 2, true, true},    {{"ushort", "uint16"}, 2, true, false},
    {{"int", "int32"}, 4, true, true},      {{"uint", "uint32"}, 4, true, false},
    {{"float", "float32"}, 4, false, true}, {{"double", "float64"}, 8, false, true},
};

struct Property {
    std::string name;
    const ScalarKind* type = nullptr;
    const ScalarKind* countType = nullptr;  ///< a list's length type; null for a scalar
};

struct Element {
    std::string name;
    long long count = 0;
    std::string where;  ///< "file:line:col: " of its count in the header
    std::vector<Property> properties;
};

const ScalarKind* kindNamed(std::string_view name) {
    for (const ScalarKind& k : kKinds)
        if (name == k.names[0] || name == k.names[1]) return &k;
    return nullptr;
}

// The body after end_header, value by value.
class Body {
public:
    Body(std::string_view bytes, Format format, TextCursor& text, const fs::path& path)
        : bytes_(bytes), format_(format), text_(text), path_(path) {}

    double value(const ScalarKind& k, const char* what) {
        if (format_ == Format::Ascii) {
            // A binary value is in its type's range by construction; a written one must be.
            if (!k.integer) return text_.number(what);
            const double bits = 8.0 * k.bytes;
            return double(text_.integer(what, k.isSigned ? -std::ldexp(1.0, int(bits) - 1) : 0.0,
                                        std::ldexp(1.0, int(bits) - k.isSigned) - 1.0));
        }
        if (bytes_.size() - at_ < std::size_t(k.bytes))
            throw MeshError(path_.string() + ": truncated: the file ends inside " + what + " (byte " +
                            std::to_string(at_) + " of the data)");
        unsigned char b[8];
        std::memcpy(b, bytes_.data() + at_, std::size_t(k.bytes));
        at_ += std::size_t(k.bytes);
        if ((format_ == Format::Big) != (std::endian::native == std::endian::big))
            std::reverse(b, b + k.bytes);
        double v = 0.0;
        switch (k.bytes) {
        case 1: v = k.isSigned ? double(std::int8_t(b[0])) : double(b[0]); break;
        case 2: v = k.isSigned ? double(load<std::int16_t>(b)) : double(load<std::uint16_t>(b)); break;
        case 4:
            v = !k.integer   ? double(load<float>(b))
                : k.isSigned ? double(load<std::int32_t>(b))
                             : double(load<std::uint32_t>(b));
            break;
        default: v = load<double>(b); break;
        }
        if (!std::isfinite(v))
            throw MeshError(path_.string() + ": " + what + " at byte " + std::to_string(at_ - k.bytes) +
                            " of the data is not a finite number");
        return v;
    }
    long long count(const ScalarKind& k, std::size_t itemBytes, const char* what) {
        const double n = value(k, what);
        if (n < 0 || n != std::floor(n)) fail(std::string(what) + " " + shortNumber(n) + " is not a count");
        // Each item needs at least itemBytes (binary) or two characters (ASCII) of what is left.
        const double left = format_ == Format::Ascii ? double(text_.remaining()) / 2 + 1
                                                     : double(bytes_.size() - at_) / double(itemBytes);
        if (n > left)
            fail(std::string(what) + " " + shortNumber(n) + " is more than the rest of the file holds");
        return static_cast<long long>(n);
    }
    std::size_t remaining() const {
        return format_ == Format::Ascii ? text_.remaining() : bytes_.size() - at_;
    }
    [[noreturn]] void fail(const std::string& what) const {
        if (format_ == Format::Ascii) text_.fail(what);
        throw MeshError(path_.string() + ": " + what + " (byte " + std::to_string(at_) + " of the data)");
    }

private:
    template <typename T>
    static T load(const unsigned char* b) {
        T v;
        std::memcpy(&v, b, sizeof v);
        return v;
    }
    std::string_view bytes_;
    std::size_t at_ = 0;
    Format format_;
    TextCursor& text_;
    const fs::path& path_;
};

struct Header {
    Format format = Format::Ascii;
    std::vector<Element> elements;
};

// The header's lines, up to end_header; the cursor left at its end.
Header readHeader(TextCursor& in, const std::string& file) {
    if (in.word() != "ply") in.fail("not a PLY file (it does not start with 'ply')");
    if (file.find("end_header") == std::string::npos)
        in.fail("truncated PLY file: the header has no end_header line");
    Header h;
    bool sawFormat = false;
    std::optional<std::string> strayLine;  // the first header line that is not PLY, with its place
    int strayLines = 0;
    for (;;) {
        const std::string_view key = in.word();
        if (key.empty()) in.fail("the header has no end_header");
        if (key == "end_header") break;
        if (key == "comment" || key == "obj_info") {
            in.skipLine();
        } else if (key == "format") {
            const std::string_view f = in.wordOnLine();
            if (f == "ascii")
                h.format = Format::Ascii;
            else if (f == "binary_little_endian")
                h.format = Format::Little;
            else if (f == "binary_big_endian")
                h.format = Format::Big;
            else
                in.fail("unknown PLY format " + printable(f) +
                        " (ascii, binary_little_endian or binary_big_endian)");
            if (in.wordOnLine() != "1.0") in.fail("PLY version is not 1.0");
            sawFormat = true;
        } else if (key == "element") {
            Element e;
            e.name = std::string(in.wordOnLine());
            if (e.name.empty()) in.fail("an element needs a name and a count");
            e.count = in.integer("an element count", 0, std::int64_t(1) << 40);
            e.where = in.where();
            h.elements.push_back(std::move(e));
        } else if (key == "property") {
            if (h.elements.empty()) in.fail("a property before any element");
            Property p;
            std::string_view type = in.wordOnLine();
            if (type == "list") {
                p.countType = kindNamed(in.wordOnLine());
                if (!p.countType || !p.countType->integer)
                    in.fail("a list's length type must be an integer type");
                type = in.wordOnLine();
            }
            p.type = kindNamed(type);
            if (!p.type) in.fail("unknown property type " + printable(type));
            p.name = std::string(in.wordOnLine());
            if (p.name.empty()) in.fail("a property needs a name");
            h.elements.back().properties.push_back(std::move(p));
        } else {
            // A misspelled keyword is an error; a line of text other tools write without
            // 'comment' ("Created by ...") is read past, as other readers do, and said once.
            static const std::vector<std::string> kKeywords{"element", "property", "comment",
                                                            "format",  "end_header", "obj_info"};
            if (const std::string meant = closestName(std::string(key), kKeywords); !meant.empty())
                in.fail("unknown header line " + printable(key) + " (did you mean '" + meant + "'?)");
            if (!strayLine) strayLine = in.where() + "header line " + printable(key) + " is not PLY";
            ++strayLines;
            in.skipLine();
        }
    }
    if (strayLines > 0)
        notice(*strayLine + (strayLines > 1 ? " (nor " + std::to_string(strayLines - 1) + " more)" : "") +
               "; read past it as a comment");
    if (!sawFormat) in.fail("the header has no format line");
    return h;
}

// Where an element's properties hold what Volt reads: positions, colors, a face's corners, an
// edge's ends (not drawn, but indices to check); -1 where absent.
struct Fields {
    int xyz[3] = {-1, -1, -1}, rgb[3] = {-1, -1, -1}, indices = -1;
    std::vector<int> edgeEnds;
};

Fields fieldsOf(const Element& e) {
    Fields f;
    for (std::size_t i = 0; i < e.properties.size(); ++i) {
        const std::string& n = e.properties[i].name;
        for (int a = 0; a < 3; ++a) {
            if (n == std::string(1, char('x' + a))) f.xyz[a] = int(i);
            if (n == (a == 0 ? "red" : a == 1 ? "green" : "blue")) f.rgb[a] = int(i);
        }
        if ((n == "vertex_indices" || n == "vertex_index") && e.properties[i].countType) f.indices = int(i);
        if (e.name == "edge" && (n == "vertex1" || n == "vertex2") && !e.properties[i].countType)
            f.edgeEnds.push_back(int(i));
    }
    return f;
}

// Refuses an element whose items cannot fit in the rest of the file: the least an item takes is
// its fixed-size fields (binary), or a digit and a blank a field (ASCII).
void checkFits(const Element& e, Format format, const Body& body) {
    if (e.count > 0 && e.properties.empty())
        throw MeshError(e.where + "element " + printable(e.name) + " has items but no properties");
    std::size_t minBytes = 0;
    for (const Property& p : e.properties) minBytes += std::size_t(p.countType ? p.countType->bytes : p.type->bytes);
    if (format == Format::Ascii) minBytes = 2 * e.properties.size();
    if (double(e.count) * double(minBytes) > double(body.remaining()) + 1)
        throw MeshError(e.where + "element " + printable(e.name) + " declares " + std::to_string(e.count) +
                        " items, more than the rest of the file holds");
}

// What the elements read so far made.
struct Reading {
    TriangleMesh mesh;
    std::vector<openvdb::Vec3s> vertexColors;
    bool anyColor = false, sawVertices = false;
};

// A vertex's color: bytes as sRGB 0 to 255, floats as linear 0 to 1.
openvdb::Vec3s vertexColor(const Element& e, const Fields& f, const std::vector<double>& values, long long item,
                           const Body& body) {
    openvdb::Vec3s c(1.0f);
    for (int a = 0; a < 3; ++a) {
        const Property& p = e.properties[f.rgb[a]];
        const double v = values[f.rgb[a]];
        if (p.type->integer ? !(v >= 0.0 && v <= 255.0) : !(v >= 0.0 && v <= 1.0))
            body.fail("vertex " + std::to_string(item) + "'s " + p.name + " " + shortNumber(v) +
                      (p.type->integer ? " is not in 0 to 255" : " is not in [0, 1]"));
        c[a] = p.type->integer ? srgbToLinear(float(v / 255.0)) : float(v);
    }
    return c;
}

// Every item of one element: vertices and faces kept, the others' indices checked.
void readElement(const Element& e, Format format, Body& body, TextCursor& in, Reading& r) {
    checkFits(e, format, body);
    const bool vertex = e.name == "vertex", face = e.name == "face";
    const Fields f = fieldsOf(e);
    TriangleMesh& mesh = r.mesh;
    if (vertex) {
        if (f.xyz[0] < 0 || f.xyz[1] < 0 || f.xyz[2] < 0) body.fail("the vertex element has no x, y and z");
        mesh.positions.reserve(std::size_t(e.count));
        r.sawVertices = true;
        r.anyColor = f.rgb[0] >= 0 && f.rgb[1] >= 0 && f.rgb[2] >= 0;
    }
    if (face && f.indices < 0) body.fail("the face element has no vertex_indices list");
    if (face && !r.sawVertices) body.fail("faces come before the vertices");
    std::vector<unsigned> corners;
    std::vector<double> values(e.properties.size());
    for (long long item = 0; item < e.count; ++item) {
        for (std::size_t i = 0; i < e.properties.size(); ++i) {
            const Property& p = e.properties[i];
            if (!p.countType) {
                values[i] = body.value(*p.type, p.name.c_str());
                continue;
            }
            const long long n = body.count(*p.countType, std::size_t(p.type->bytes), "a list length");
            if (int(i) == f.indices) corners.clear();
            for (long long k = 0; k < n; ++k) {
                const double v = body.value(*p.type, "a list item");
                if (int(i) != f.indices) continue;
                if (v < 0 || v >= double(mesh.positions.size()) || v != std::floor(v))
                    body.fail("face " + std::to_string(item) + " refers to vertex " + shortNumber(v) + " of " +
                              std::to_string(mesh.positions.size()));
                corners.push_back(static_cast<unsigned>(v));
            }
        }
        for (const int i : f.edgeEnds)
            if (values[i] < 0 || values[i] >= double(mesh.positions.size()))
                body.fail("edge " + std::to_string(item) + " refers to vertex " + shortNumber(values[i]) + " of " +
                          std::to_string(mesh.positions.size()));
        // ASCII: an element a line.
        if (format == Format::Ascii && in.moreOnLine())
            in.wordOnLine(), in.fail("more values on the line than " + e.name + "'s properties");
        if (vertex) {
            mesh.positions.emplace_back(values[f.xyz[0]], values[f.xyz[1]], values[f.xyz[2]]);
            r.vertexColors.push_back(r.anyColor ? vertexColor(e, f, values, item, body) : openvdb::Vec3s(1.0f));
        } else if (face) {
            if (corners.size() < 3) body.fail("face " + std::to_string(item) + " has fewer than 3 corners");
            appendFan(mesh, corners, r.anyColor ? &r.vertexColors : nullptr);
        }
    }
}

}  // namespace

TriangleMesh readPly(const fs::path& path) {
    const std::string file = readWholeFile(path, raiseMeshError);
    TextCursor in(file, path.string(), 0, raiseMeshError);
    const Header header = readHeader(in, file);
    // Binary data starts after the newline that ends end_header.
    std::size_t dataStart = in.offset();
    if (dataStart < file.size() && file[dataStart] == '\r') ++dataStart;
    if (dataStart < file.size() && file[dataStart] == '\n') ++dataStart;
    Body body(std::string_view(file).substr(dataStart), header.format, in, path);
    Reading r;
    for (const Element& e : header.elements) readElement(e, header.format, body, in, r);
    return std::move(r.mesh);
}

}  // namespace volt
