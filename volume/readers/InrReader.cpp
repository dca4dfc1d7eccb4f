// Inrimage (INRIA, the format of CGAL's 3D mesher and MedINRIA): a text header of KEY=VALUE lines
// between "#INRIMAGE-4#{" and "##}", padded to a multiple of 256 bytes, then the samples.

#include "util/InputChecks.h"
#include "volume/ScanImport.h"

#include <cmath>
#include <cstdlib>

#include <map>
#include <sstream>

namespace volt {
namespace fs = std::filesystem;

ScanArray readInr(const fs::path& path, const ImportOptions&) {
    std::vector<unsigned char> bytes = readFileBytes(path);
    const std::string head(bytes.begin(),
                           bytes.begin() + std::ptrdiff_t(std::min<std::size_t>(bytes.size(), 1 << 16)));
    if (head.rfind("#INRIMAGE-4#{", 0) != 0)
        scanError(path, "not an Inrimage file (no #INRIMAGE-4#{ header)");
    const std::size_t end = head.find("##}");
    if (end == std::string::npos) scanError(path, "truncated Inrimage header (no ##})");
    const std::size_t headerBytes = (end + 4 + 255) / 256 * 256;

    std::map<std::string, std::string> keys;
    std::istringstream lines(head.substr(0, end));
    int lineNo = 0;
    for (std::string line; std::getline(lines, line);) {
        ++lineNo;
        if (line.empty() || line[0] == '#') continue;
        const std::size_t eq = line.find('=');
        if (eq == std::string::npos)
            scanError(path,
                      "line " + std::to_string(lineNo) + ": expected KEY=VALUE, got " + printable(line));
        keys[line.substr(0, eq)] = line.substr(eq + 1);
    }
    auto number = [&](const char* key, double fallback) {
        const auto it = keys.find(key);
        if (it == keys.end()) return fallback;
        char* end = nullptr;
        const double v = std::strtod(it->second.c_str(), &end);
        // "16 bits" reads as 16; a value must start with a finite number.
        if (end == it->second.c_str() || !std::isfinite(v))
            scanError(path, std::string(key) + "=" + printable(it->second) + " is not a finite number");
        return v;
    };
    ScanArray scan;
    const char* dimKeys[3] = {"XDIM", "YDIM", "ZDIM"};
    for (int a = 0; a < 3; ++a) {
        if (!keys.count(dimKeys[a])) scanError(path, std::string("Inrimage header has no ") + dimKeys[a]);
        const double d = number(dimKeys[a], 0);
        if (!(d >= 1 && d <= double(1 << 30)) || d != std::floor(d))
            scanError(path, std::string(dimKeys[a]) + "=" + printable(keys[dimKeys[a]]) +
                                " is not a whole number of voxels from 1 to 2^30");
        scan.dims[a] = static_cast<std::int64_t>(d);
    }
    if (number("VDIM", 1) != 1)
        scanError(path, "VDIM=" + printable(keys["VDIM"]) + ": Volt imports scalar images (VDIM=1)");
    const std::string type = keys["TYPE"];
    // "16 bits" reads as 16; a size that is none of 8, 16, 32 or 64 reads as 0 (not cast: a
    // number past int's range would be undefined).
    const double pixsize = number("PIXSIZE", 8);
    const int bits = pixsize == 8 || pixsize == 16 || pixsize == 32 || pixsize == 64 ? int(pixsize) : 0;
    if (type == "float") {
        if (bits != 32 && bits != 64) scanError(path, "TYPE=float needs PIXSIZE=32 or 64 bits");
        scan.type = bits == 32 ? ScalarType::Float32 : ScalarType::Float64;
    } else if (type == "unsigned fixed" || type == "signed fixed") {
        const bool sign = type[0] == 's';
        switch (bits) {
        case 8: scan.type = sign ? ScalarType::Int8 : ScalarType::UInt8; break;
        case 16: scan.type = sign ? ScalarType::Int16 : ScalarType::UInt16; break;
        case 32: scan.type = sign ? ScalarType::Int32 : ScalarType::UInt32; break;
        case 64: scan.type = sign ? ScalarType::Int64 : ScalarType::UInt64; break;
        default: scanError(path, "PIXSIZE=" + printable(keys["PIXSIZE"]) + " is not 8, 16, 32 or 64 bits");
        }
    } else {
        scanError(path, "TYPE=" + printable(type) + " is not unsigned fixed, signed fixed or float");
    }
    const std::string cpu = keys.count("CPU") ? keys["CPU"] : "decm";
    if (cpu == "sun" || cpu == "sgi")
        scan.bigEndian = true;
    else if (cpu == "decm" || cpu == "alpha" || cpu == "pc")
        scan.bigEndian = false;
    else
        scanError(path, "CPU=" + printable(cpu) + " is not decm, alpha, pc, sun or sgi");
    scan.worldFromIndex = spacingTransform({number("VX", 1.0), number("VY", 1.0), number("VZ", 1.0)});
    for (int a = 0; a < 3; ++a)
        scan.worldFromIndex.offset[a] = number(a == 0 ? "XO" : a == 1 ? "YO" : "ZO", 0.0);

    bytes.erase(bytes.begin(), bytes.begin() + std::ptrdiff_t(std::min(headerBytes, bytes.size())));
    scan.bytes = std::move(bytes);
    return scan;
}

}  // namespace volt
