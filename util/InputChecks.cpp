#include "util/InputChecks.h"

#include "util/MemoryBudget.h"

#include <cstdio>
#include <stdexcept>

namespace volt {

std::string tooMuchMemory(double bytes) {
    const double limit = defaultMemoryLimit();
    if (bytes <= limit) return {};
    if (!std::isfinite(bytes)) return "needs unbounded memory, more than this machine allows (" + formatGiB(limit) + ")";
    // Two figures that would print alike are given to more places.
    std::string need = formatGiB(bytes), allowed = formatGiB(limit);
    for (int digits = 2; need == allowed && digits <= 4; ++digits) {
        char a[32], b[32];
        std::snprintf(a, sizeof a, "%.*f GiB", digits, bytes / double(1u << 30));
        std::snprintf(b, sizeof b, "%.*f GiB", digits, limit / double(1u << 30));
        need = a, allowed = b;
    }
    return "needs " + need + ", more than this machine allows (" + allowed + ")";
}

namespace {

std::string escaped(std::string_view text, std::size_t max, bool quotes) {
    std::string out;
    std::size_t shown = 0;
    for (const char ch : text) {
        if (shown == max) {
            out += "...";
            break;
        }
        const auto c = static_cast<unsigned char>(ch);
        if (c == '\n' && !quotes) {  // a library's message of several lines
            out += "; ";
        } else if (c >= 0x20 && c < 0x7f && (c != '\'' || !quotes)) {
            out += ch;
        } else {
            char hex[8];
            std::snprintf(hex, sizeof hex, "\\x%02x", c);
            out += hex;
        }
        ++shown;
    }
    return out;
}

}  // namespace

std::string printable(std::string_view text, std::size_t max) {
    std::string out(1, '\'');
    out += escaped(text, max, true);
    out += '\'';
    return out;
}

std::string plain(std::string_view text, std::size_t max) { return escaped(text, max, false); }

std::string oneLine(std::string_view message) {
    std::string out;
    for (const char c : message) out += static_cast<unsigned char>(c) < 0x20 || c == 0x7f ? ' ' : c;
    return out;
}

void requirePositive(double v, const char* what) {
    if (!(v > 0.0) || !std::isfinite(v)) throw std::invalid_argument(std::string(what) + " must be positive");
}

void requireFinite(double v, const char* what) {
    if (!std::isfinite(v)) throw std::invalid_argument(std::string(what) + " must be finite");
}

std::string shortNumber(double value) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6g", value);
    return buf;
}

}  // namespace volt
