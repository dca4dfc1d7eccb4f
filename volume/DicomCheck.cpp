#include "volume/DicomCheck.h"

#include "util/InputChecks.h"

#include <cstdint>
#include <cstdio>
#include <cstring>

namespace volt {

namespace {

constexpr std::uint32_t kUndefined = 0xffffffffu;
constexpr int kMaxDepth = 32;

std::string tagName(std::uint16_t group, std::uint16_t element) {
    char s[16];
    std::snprintf(s, sizeof s, "(%04X,%04X)", group, element);
    return s;
}

bool isVr(const unsigned char* p) { return p[0] >= 'A' && p[0] <= 'Z' && p[1] >= 'A' && p[1] <= 'Z'; }

// One of the standard's value representations: GDCM asserts on an explicit element with another.
bool validVr(const unsigned char* p) {
    static const char* kVrs[] = {"AE", "AS", "AT", "CS", "DA", "DS", "DT", "FL", "FD", "IS", "LO", "LT", "OB", "OD", "OF",
                                 "OL", "OV", "OW", "PN", "SH", "SL", "SQ", "SS", "ST", "SV", "TM", "UC", "UI", "UL", "UN",
                                 "UR", "US", "UT", "UV"};
    for (const char* v : kVrs)
        if (p[0] == v[0] && p[1] == v[1]) return true;
    return false;
}

std::string vrProblem(const unsigned char* e, std::size_t pos) {
    return "element " + tagName(std::uint16_t(e[0] | e[1] << 8), std::uint16_t(e[2] | e[3] << 8)) + " at byte " +
           std::to_string(pos) + " has no valid value representation (" + printable({reinterpret_cast<const char*>(e + 4), 2}) + ")";
}

// The value representations whose length takes 4 bytes after 2 reserved ones.
bool longVr(const unsigned char* p) {
    static const char* kLong[] = {"OB", "OD", "OF", "OL", "OV", "OW", "SQ", "SV", "UC", "UN", "UR", "UT", "UV"};
    for (const char* v : kLong)
        if (p[0] == v[0] && p[1] == v[1]) return true;
    return false;
}

class Walker {
public:
    Walker(const unsigned char* d, std::size_t size, bool explicitVr, bool big)
        : d_(d), size_(size), explicit_(explicitVr), big_(big) {}

    const std::string& problem() const { return problem_; }

    // Elements from pos to end, or to an item delimiter when the item has no length.
    bool dataset(std::size_t& pos, std::size_t end, bool untilDelimiter, int depth) {
        while (pos < end) {
            if (end - pos < 8) return fail("the file ends inside an element's header at byte " + std::to_string(pos));
            const std::uint16_t group = u16(pos), element = u16(pos + 2);
            if (group == 0xfffe) {  // a delimiter (an item tag does not belong here)
                if (element != 0xe00d && element != 0xe0dd)
                    return fail("an item stands among elements at byte " + std::to_string(pos));
                pos += 8;
                if (untilDelimiter && element == 0xe00d) return true;
                continue;
            }
            std::size_t header = 8;
            std::uint32_t length;
            bool sequence = false, implicitInside = !explicit_;
            if (explicit_) {
                if (!validVr(d_ + pos + 4)) return fail(vrProblem(d_ + pos, pos));
                if (longVr(d_ + pos + 4)) {
                    if (end - pos < 12)
                        return fail("the file ends inside an element's header at byte " + std::to_string(pos));
                    header = 12, length = u32(pos + 8);
                } else {
                    length = u16(pos + 6);
                }
                sequence = d_[pos + 4] == 'S' && d_[pos + 5] == 'Q';
                // An unknown element of undefined length is an implicit VR sequence.
                implicitInside = d_[pos + 4] == 'U' && d_[pos + 5] == 'N';
            } else {
                length = u32(pos + 4);
            }
            const std::size_t value = pos + header;
            const bool pixels = group == 0x7fe0 && element == 0x0010;
            if (length == kUndefined) {
                if (depth >= kMaxDepth) return fail("its sequences nest deeper than 32");
                pos = value;
                if (!items(pos, end, true, depth + 1, pixels, implicitInside)) return false;
                continue;
            }
            if (length > end - value)
                return fail(std::string(end == size_ ? "truncated: " : "") + "element " + tagName(group, element) +
                            " at byte " + std::to_string(pos) + " declares " +
                            std::to_string(length) + " bytes, " + std::to_string(end - value) + " are left");
            // A value that begins with an item is a sequence (an implicit VR file does not say).
            const bool nested = sequence || (!pixels && length >= 8 && u16(value) == 0xfffe && u16(value + 2) == 0xe000);
            if (nested) {
                if (depth >= kMaxDepth) return fail("its sequences nest deeper than 32");
                std::size_t p = value;
                if (!items(p, value + length, false, depth + 1, false, implicitInside)) return false;
            }
            pos = value + length;
        }
        if (untilDelimiter) return fail("the file ends inside an item");
        return true;
    }

private:
    // A sequence's items from pos to end, or to its delimiter; an encapsulated pixel element's
    // fragments are bytes, not data sets.
    bool items(std::size_t& pos, std::size_t end, bool untilDelimiter, int depth, bool fragments, bool implicitInside) {
        const bool outer = explicit_;
        explicit_ = !implicitInside && explicit_;
        const bool ok = itemsIn(pos, end, untilDelimiter, depth, fragments);
        explicit_ = outer;
        return ok;
    }
    bool itemsIn(std::size_t& pos, std::size_t end, bool untilDelimiter, int depth, bool fragments) {
        while (pos < end) {
            if (end - pos < 8) return fail("the file ends inside an item's header at byte " + std::to_string(pos));
            const std::uint16_t group = u16(pos), element = u16(pos + 2);
            const std::uint32_t length = u32(pos + 4);
            if (group != 0xfffe || (element != 0xe000 && element != 0xe0dd))
                return fail("a sequence holds " + tagName(group, element) + " at byte " + std::to_string(pos) +
                            ", not an item");
            pos += 8;
            if (element == 0xe0dd) return true;
            if (length == kUndefined) {
                if (fragments) return fail("a fragment of its pixel data has no length");
                if (!dataset(pos, end, true, depth + 1)) return false;
                continue;
            }
            if (length > end - pos)
                return fail(std::string(end == size_ ? "truncated: " : "") + "an item at byte " +
                            std::to_string(pos - 8) + " declares " + std::to_string(length) +
                            " bytes, " + std::to_string(end - pos) + " are left");
            if (!fragments) {
                std::size_t p = pos;
                if (!dataset(p, pos + length, false, depth + 1)) return false;
            }
            pos += length;
        }
        if (untilDelimiter) return fail("the file ends inside a sequence");
        return true;
    }

    std::uint16_t u16(std::size_t at) const {
        return big_ ? std::uint16_t(d_[at] << 8 | d_[at + 1]) : std::uint16_t(d_[at] | d_[at + 1] << 8);
    }
    std::uint32_t u32(std::size_t at) const {
        return big_ ? std::uint32_t(u16(at)) << 16 | u16(at + 2) : std::uint32_t(u16(at)) | std::uint32_t(u16(at + 2)) << 16;
    }
    bool fail(std::string why) {
        problem_ = std::move(why);
        return false;
    }

    const unsigned char* d_;
    std::size_t size_;
    bool explicit_, big_;
    std::string problem_;
};

}  // namespace

DicomStructure checkDicomStructure(const unsigned char* data, std::size_t size) {
    const bool magic = size >= 132 && std::memcmp(data + 128, "DICM", 4) == 0;
    std::size_t pos = magic ? 132 : 0;
    auto group = [&](std::size_t at) { return std::uint16_t(data[at] | data[at + 1] << 8); };
    if (!magic && (size < 8 || (group(0) != 0x0002 && group(0) != 0x0008)))
        return {DicomShape::NotDicom, ""};
    // The meta group: explicit VR little endian, its transfer syntax in (0002,0010).
    std::string syntax;
    const bool hasMeta = pos + 8 <= size && group(pos) == 0x0002;
    while (pos + 8 <= size && group(pos) == 0x0002) {
        const unsigned char* e = data + pos;
        auto u32 = [&](std::size_t at) { return std::size_t(e[at] | e[at + 1] << 8 | e[at + 2] << 16) | std::size_t(e[at + 3]) << 24; };
        std::size_t header = 8, length = std::size_t(e[6] | e[7] << 8);
        if (!validVr(e + 4)) {
            return {DicomShape::Broken, "its meta group's " + vrProblem(e, pos)};
        } else if (longVr(e + 4)) {
            if (pos + 12 > size) return {DicomShape::Broken, "the file ends inside its meta group"};
            header = 12, length = u32(8);
        }
        if (length > size - pos - header)
            return {DicomShape::Broken, "meta element at byte " + std::to_string(pos) + " declares " +
                                            std::to_string(length) + " bytes, " + std::to_string(size - pos - header) +
                                            " are left"};
        if ((e[2] | e[3] << 8) == 0x0010) {
            syntax.assign(reinterpret_cast<const char*>(e + header), length);
            while (!syntax.empty() && (syntax.back() == '\0' || syntax.back() == ' ')) syntax.pop_back();
        }
        pos += header + length;
    }
    bool explicitVr = true, big = false;
    if (!hasMeta) {
        explicitVr = pos + 6 <= size && isVr(data + pos + 4);  // no meta group: as the first element looks
    } else if (syntax == "1.2.840.10008.1.2") {
        explicitVr = false;
    } else if (syntax == "1.2.840.10008.1.2.2") {
        big = true;
    } else if (syntax == "1.2.840.10008.1.2.1.99") {
        // Deflated: the walk would need it inflated; deflate inflates by 1032 to 1 at most.
        if (const std::string why = tooMuchMemory(1032.0 * double(size - pos)); !why.empty())
            return {DicomShape::Broken, "its deflated data set inflated " + why};
        return {DicomShape::Whole, ""};
    }
    // Some writers encode the data set implicitly under an explicit syntax (pydicom's
    // SC_rgb_jpeg.dcm): GDCM reads it so when its first element has no VR, and so does the walk.
    if (explicitVr && pos + 6 <= size && !validVr(data + pos + 4)) explicitVr = false;
    Walker walker(data, size, explicitVr, big);
    if (!walker.dataset(pos, size, false, 0)) return {DicomShape::Broken, walker.problem()};
    return {DicomShape::Whole, ""};
}

}  // namespace volt
