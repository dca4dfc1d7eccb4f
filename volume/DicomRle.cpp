#include "volume/DicomRle.h"

#include <algorithm>
#include <cstdint>

namespace volt {

std::string decodeRleFrame(const unsigned char* fragment, std::size_t size, int bytesPerSample,
                           std::size_t samples, unsigned char* out) {
    constexpr std::size_t kHeader = 64;
    if (size < kHeader)
        return "its RLE frame holds " + std::to_string(size) + " bytes, less than the 64 of its header";
    auto word = [&](int i) {
        const unsigned char* w = fragment + 4 * i;
        return std::uint32_t(w[0]) | std::uint32_t(w[1]) << 8 | std::uint32_t(w[2]) << 16 |
               std::uint32_t(w[3]) << 24;
    };
    const std::uint32_t segments = word(0);
    if (segments != std::uint32_t(bytesPerSample))
        return "its RLE frame has " + std::to_string(segments) + " segments where its " +
               std::to_string(bytesPerSample) + "-byte samples need one for each byte";
    for (int s = 0; s < bytesPerSample; ++s) {
        // A segment runs from its offset to the next one's, the last to the fragment's end.
        const std::size_t begin = word(1 + s), end = s + 1 < bytesPerSample ? word(2 + s) : size;
        const std::string which = "its RLE segment " + std::to_string(s + 1);
        if (begin < kHeader || begin > end || end > size)
            return which + " lies outside its frame (bytes " + std::to_string(begin) + " to " +
                   std::to_string(end) + " of " + std::to_string(size) + ")";
        unsigned char* plane = out + (bytesPerSample - 1 - s);  // the most significant byte first
        std::size_t at = 0, i = begin;
        auto put = [&](const unsigned char* from, std::size_t count, bool repeat) {
            const std::size_t take = std::min(count, samples - at);  // a segment may pad past its samples
            for (std::size_t k = 0; k < take; ++k)
                plane[(at + k) * std::size_t(bytesPerSample)] = from[repeat ? 0 : k];
            at += take;
        };
        while (at < samples && i < end) {
            const int n = static_cast<signed char>(fragment[i++]);
            if (n >= 0) {  // the next n + 1 bytes as they are
                const std::size_t count = std::size_t(n) + 1;
                if (count > end - i) return which + " ends inside a run of literal bytes";
                put(fragment + i, count, false);
                i += count;
            } else if (n != -128) {  // the next byte 1 - n times (-128: nothing)
                if (i == end) return which + " ends inside a repeated byte";
                put(fragment + i, std::size_t(1 - n), true);
                ++i;
            }
        }
        if (at < samples)
            return which + " decodes to " + std::to_string(at) + " bytes where its frame has " +
                   std::to_string(samples) + " samples";
    }
    return {};
}

}  // namespace volt
