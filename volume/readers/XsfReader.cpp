// XCrySDen's XSF (.xsf, .xsf.gz; written by Quantum ESPRESSO's pp.x, VASP tools, CRYSTAL, ...):
// keyword sections. Read: ATOMS and PRIMCOORD (atoms by number or symbol, in Angstrom) and
// BEGIN_BLOCK_DATAGRID_3D blocks, each holding grids "DATAGRID_3D_name" (or BEGIN_DATAGRID_3D_):
// the point counts, the origin, three spanning vectors of the cell, the values x fastest, then
// END_DATAGRID_3D. The grid is general: its counts include the cell's far faces, so the spacing
// along an axis is its vector over (count - 1); the cell may be oblique and becomes the volume's
// transform. Everything else (PRIMVEC, 2-D grids, band grids) is skipped. The 3-D grids of all
// blocks are the data sets, numbered from 0 in file order; `--select N` picks one.

#include "util/InputChecks.h"
#include "util/TextCursor.h"
#include "volume/ScanImport.h"

#include <algorithm>
#include <cctype>
#include <string_view>

namespace volt {
namespace fs = std::filesystem;

namespace {

std::string upper(std::string_view w) {
    std::string u(w);
    for (char& c : u) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    return u;
}

bool startsWith(const std::string& s, std::string_view prefix) { return s.rfind(prefix, 0) == 0; }

// An atom's first word: an atomic number or a one- or two-letter element symbol.
bool isElement(std::string_view w) {
    if (!w.empty() && std::all_of(w.begin(), w.end(), [](char c) { return std::isdigit((unsigned char)c); }))
        return w.size() <= 3;
    return (w.size() == 1 || w.size() == 2) &&
           std::all_of(w.begin(), w.end(), [](char c) { return std::isalpha((unsigned char)c); });
}

bool isGridStart(const std::string& u) {
    return startsWith(u, "BEGIN_DATAGRID_3D") || startsWith(u, "DATAGRID_3D") || startsWith(u, "DATAGRID3D");
}

class XsfFile {
public:
    XsfFile(const fs::path& path, const std::vector<unsigned char>& bytes, int select)
        : path_(path),
          select_(select),
          in_(std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()), path.string(), '#',
              raiseVolumeError) {}

    ScanArray read() {
        enum class Section { Other, Atoms, Block } section = Section::Other;
        while (!in_.atEnd()) {
            const std::string_view w = in_.word();
            const std::string u = upper(w);
            if (u == "ATOMS") {
                section = Section::Atoms, in_.skipLine();
            } else if (u == "PRIMCOORD") {
                in_.skipLine();
                const long long n = in_.integer("the atom count", 0, 10000000);
                in_.skipLine();
                for (long long i = 0; i < n; ++i) atom(in_.word());
                section = Section::Other;
            } else if (startsWith(u, "BEGIN_BLOCK_DATAGRID_3D") || startsWith(u, "BEGIN_BLOCK_DATAGRID3D")) {
                in_.skipLine();
                const std::string_view name = in_.restOfLine();
                const auto first = name.find_first_not_of(" \t"), last = name.find_last_not_of(" \t");
                block_ =
                    first == std::string_view::npos ? "" : std::string(name.substr(first, last - first + 1));
                section = Section::Block;
            } else if (section == Section::Block && isGridStart(u)) {
                grid(w);
            } else if (startsWith(u, "END_BLOCK_DATAGRID")) {
                section = Section::Other;
            } else if (section == Section::Atoms && isElement(w)) {
                atom(w);
            } else {
                if (section == Section::Atoms) section = Section::Other;
                in_.skipLine();  // a section Volt does not read, or its numbers
            }
        }
        if (sets_ == 0) scanError(path_, "has no 3-D data grid (no BEGIN_BLOCK_DATAGRID_3D block)");
        if (select_ < 0 || select_ >= sets_)
            scanError(path_, "has " + std::to_string(sets_) + " data set(s); there is no data set " +
                                 std::to_string(select_));
        scan_.extra["units"] = "angstrom";
        scan_.extra["atoms"] = atoms_;
        scan_.extra["data_sets"] = std::to_string(sets_);
        scan_.extra["data_set"] = std::to_string(select_);
        return std::move(scan_);
    }

private:
    void atom(std::string_view element) {
        if (!isElement(element))
            in_.fail("expected an atomic number or element symbol, found " + printable(element));
        openvdb::Vec3d p;
        for (int c = 0; c < 3; ++c) p[c] = in_.numberOnLine("an atom's position");
        in_.skipLine();  // forces, when given
        if (++atomCount_ <= 10000)
            atoms_ += (atoms_.empty() ? "" : "; ") + std::string(element) + " " + shortNumber(p[0]) + " " +
                      shortNumber(p[1]) + " " + shortNumber(p[2]);
    }

    void grid(std::string_view header) {
        std::string name(header);
        for (const char* prefix : {"BEGIN_DATAGRID_3D", "DATAGRID_3D", "DATAGRID3D"})
            if (startsWith(upper(name), prefix)) name = name.substr(std::string_view(prefix).size());
        if (!name.empty() && name[0] == '_') name.erase(0, 1);
        in_.skipLine();
        std::array<std::int64_t, 3> dims{};
        for (auto& n : dims) n = in_.integer("a point count", 2, 1LL << 30);
        openvdb::Vec3d origin;
        for (int c = 0; c < 3; ++c) origin[c] = in_.number("the origin");
        Affine cell;
        for (int a = 0; a < 3; ++a)
            for (int c = 0; c < 3; ++c)
                cell.linear(c, a) = in_.number("a spanning vector") / double(dims[a] - 1);
        const double points = double(dims[0]) * double(dims[1]) * double(dims[2]);
        // At least a character and a space a value: a grid larger than the text is truncated.
        if (points * 2.0 > double(in_.remaining()) + 2.0)
            in_.fail("truncated: the grid's " + shortNumber(points) + " values cannot fit in the " +
                     std::to_string(in_.remaining()) + " bytes left");
        const bool keep = sets_++ == select_;
        float* out = nullptr;
        if (keep) {
            if (const std::string why = tooMuchMemory(points * 4.0 * 3.0); !why.empty())
                in_.fail("a " + std::to_string(dims[0]) + "x" + std::to_string(dims[1]) + "x" +
                         std::to_string(dims[2]) + " grid " + why);
            scan_.dims = dims;
            scan_.type = ScalarType::Float32;
            scan_.bytes.resize(std::size_t(points) * sizeof(float));
            scan_.worldFromIndex = cell;
            scan_.worldFromIndex.offset = origin;
            std::string label = block_ + (name.empty() ? "" : " " + name);
            std::replace_if(
                label.begin(), label.end(), [](char c) { return !std::isprint((unsigned char)c); }, '?');
            scan_.extra["data_set_name"] = label.substr(0, 80);
            out = reinterpret_cast<float*>(scan_.bytes.data());
        }
        // The file's order is the array's: x fastest.
        for (std::size_t i = 0, n = std::size_t(points); i < n; ++i) {
            const double v = in_.number("a value");
            if (keep) out[i] = float(v);
        }
        const std::string end = upper(in_.word());
        if (end != "END_DATAGRID_3D" && end != "END_DATAGRID3D")
            in_.fail("expected END_DATAGRID_3D after the grid's " + shortNumber(points) + " values, found " +
                     (end.empty() ? "the file's end" : printable(end)));
    }

    const fs::path& path_;
    int select_;
    TextCursor in_;
    ScanArray scan_;
    std::string block_, atoms_;
    long long atomCount_ = 0;
    int sets_ = 0;
};

}  // namespace

ScanArray readXsf(const fs::path& path, const ImportOptions& options) {
    // The most text the grids declared so far can need: each grid's header line is followed by
    // its counts. Scanned as the file is read, each line once.
    struct Declared {
        std::size_t scanned = 0;
        double values = 0.0;
        bool countsNext = false;
    };
    auto declared = [state = std::make_shared<Declared>()](std::string_view text) {
        Declared& d = *state;
        for (std::size_t end; (end = text.find('\n', d.scanned)) != std::string_view::npos; d.scanned = end + 1) {
            std::string line(text.substr(d.scanned, end - d.scanned));
            if (d.countsNext) {
                double n[3] = {0, 0, 0};
                if (std::sscanf(line.c_str(), "%lf %lf %lf", &n[0], &n[1], &n[2]) == 3)
                    d.values += std::abs(n[0] * n[1] * n[2]);
                d.countsNext = false;
            }
            const std::size_t first = line.find_first_not_of(" \t");
            if (first == std::string::npos) continue;
            std::transform(line.begin(), line.end(), line.begin(), [](unsigned char c) { return std::toupper(c); });
            d.countsNext = isGridStart(line.substr(first));
        }
        return textBytesFor(d.values);
    };
    const std::vector<unsigned char> bytes = readFileBytes(path, declared);
    return XsfFile(path, bytes, options.select.value_or(0)).read();
}

}  // namespace volt
