#include "util/PngWriter.h"

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>
#include <zlib.h>

#include <algorithm>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace volt {
namespace {

class PngFile {
public:
    PngFile(const std::filesystem::path& path) : path_(path), file_(std::fopen(path.c_str(), "wb")) {
        if (!file_) fail();
    }
    ~PngFile() {
        if (file_) std::fclose(file_);
    }
    [[noreturn]] void fail() const { throw std::runtime_error(path_.string() + ": cannot write image"); }

    void bytes(const void* data, std::size_t n) {
        if (std::fwrite(data, 1, n, file_) != n) fail();
        crc_ = crc32(crc_, static_cast<const Bytef*>(data), static_cast<uInt>(n));
    }
    void u32(std::uint32_t v) {
        const unsigned char b[4] = {static_cast<unsigned char>(v >> 24), static_cast<unsigned char>(v >> 16),
                                    static_cast<unsigned char>(v >> 8), static_cast<unsigned char>(v)};
        bytes(b, 4);
    }
    // A chunk: its length, then its type and data under one CRC.
    void begin(std::uint32_t length, const char* type) {
        u32(length);
        crc_ = crc32(0, nullptr, 0);
        bytes(type, 4);
    }
    void end() { u32(static_cast<std::uint32_t>(crc_)); }
    long tell() const { return std::ftell(file_); }
    void patchLength(long at, std::uint32_t length) {
        const long here = tell();
        const uLong crc = crc_;
        if (std::fseek(file_, at, SEEK_SET) != 0) fail();
        u32(length);
        if (std::fseek(file_, here, SEEK_SET) != 0) fail();
        crc_ = crc;
    }
    void close() {
        if (std::fclose(std::exchange(file_, nullptr)) != 0) fail();
    }

private:
    std::filesystem::path path_;
    std::FILE* file_;
    uLong crc_ = 0;
};

int paeth(int a, int b, int c) {
    const int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
    return pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
}

// A row filtered by PNG filter `type` (0 none, 1 sub, 2 up, 3 average, 4 Paeth) into out; above
// the first row is a row of zeros.
void filterRow(const unsigned char* row, const unsigned char* above, int bytes, int n, int type,
               unsigned char* out) {
    for (int i = 0; i < n && i < bytes; ++i)  // no pixel to the left
        out[i] = static_cast<unsigned char>(row[i] - (type == 2 || type == 4 ? above[i]
                                                      : type == 3            ? above[i] >> 1
                                                                             : 0));
    switch (type) {
    case 0:
        for (int i = n; i < bytes; ++i) out[i] = row[i];
        break;
    case 1:
        for (int i = n; i < bytes; ++i) out[i] = static_cast<unsigned char>(row[i] - row[i - n]);
        break;
    case 2:
        for (int i = n; i < bytes; ++i) out[i] = static_cast<unsigned char>(row[i] - above[i]);
        break;
    case 3:
        for (int i = n; i < bytes; ++i)
            out[i] = static_cast<unsigned char>(row[i] - ((row[i - n] + above[i]) >> 1));
        break;
    default:
        for (int i = n; i < bytes; ++i)
            out[i] = static_cast<unsigned char>(row[i] - paeth(row[i - n], above[i], above[i - n]));
    }
}

// Rows are filtered and compressed in chunks of about kChunk bytes on all threads, as pigz
// does: each chunk a raw deflate stream of its own, primed with the 32 KiB of filtered rows
// before it and ended on a byte boundary (a sync flush), so that the chunks joined are one zlib
// stream. A chunk's bytes do not depend on the threads, and an image of one chunk is what one
// stream would give. Chunks are done a group at a time, so writing holds a few of them.
constexpr std::size_t kChunk = std::size_t(256) << 10;
constexpr int kLevel = 3;
constexpr std::size_t kWindow = std::size_t(32) << 10;

class Filtered {
public:
    Filtered(const unsigned char* pixels, int width, int channels)
        : pixels_(pixels), rowBytes_(std::size_t(width) * channels), channels_(channels),
          zeros_(rowBytes_) {}
    std::size_t lineBytes() const { return rowBytes_ + 1; }
    // Row y with the filter that leaves the smallest sum of bytes, after its filter type.
    void row(int y, unsigned char* line, std::vector<unsigned char>& candidate) const {
        const unsigned char* row = pixels_ + std::size_t(y) * rowBytes_;
        const unsigned char* above = y > 0 ? row - rowBytes_ : zeros_.data();
        const int bytes = static_cast<int>(rowBytes_);
        long bestSum = -1;
        for (int type = 0; type < 5; ++type) {
            filterRow(row, above, bytes, channels_, type, candidate.data());
            long sum = 0;
            for (unsigned char b : candidate) sum += std::abs(static_cast<signed char>(b));
            if (bestSum < 0 || sum < bestSum)
                bestSum = sum, line[0] = static_cast<unsigned char>(type),
                std::copy(candidate.begin(), candidate.end(), line + 1);
        }
    }

private:
    const unsigned char* pixels_;
    std::size_t rowBytes_;
    int channels_;
    std::vector<unsigned char> zeros_;
};

struct Chunk {
    std::vector<unsigned char> deflated;
    uLong adler = 0;
    std::size_t bytes = 0;  ///< filtered bytes in
};

// Rows [y0, y1) filtered and deflated; the last chunk finishes the stream. False where zlib fails.
bool deflateRows(const Filtered& f, int y0, int y1, bool last, Chunk& c) {
    const std::size_t line = f.lineBytes();
    const int primer = y0 == 0 ? 0 : static_cast<int>(std::min<std::size_t>(y0, (kWindow + line - 1) / line));
    std::vector<unsigned char> in(std::size_t(primer + y1 - y0) * line), candidate(line - 1);
    for (int y = y0 - primer; y < y1; ++y) f.row(y, &in[std::size_t(y - y0 + primer) * line], candidate);
    const unsigned char* rows = in.data() + std::size_t(primer) * line;
    c.bytes = std::size_t(y1 - y0) * line;
    c.adler = adler32(adler32(0, nullptr, 0), rows, static_cast<uInt>(c.bytes));
    z_stream z{};
    if (deflateInit2(&z, kLevel, Z_DEFLATED, -15, 8, Z_DEFAULT_STRATEGY) != Z_OK) return false;
    std::unique_ptr<z_stream, int (*)(z_stream*)> zlib(&z, deflateEnd);
    if (primer > 0) {
        const std::size_t dictionary = std::min(kWindow, std::size_t(primer) * line);
        deflateSetDictionary(&z, rows - dictionary, static_cast<uInt>(dictionary));
    }
    c.deflated.resize(deflateBound(&z, c.bytes) + 16);
    z.next_in = const_cast<unsigned char*>(rows), z.avail_in = static_cast<uInt>(c.bytes);
    z.next_out = c.deflated.data(), z.avail_out = static_cast<uInt>(c.deflated.size());
    const int status = deflate(&z, last ? Z_FINISH : Z_SYNC_FLUSH);
    if (status == Z_STREAM_ERROR || z.avail_in != 0 || (last && status != Z_STREAM_END)) return false;
    c.deflated.resize(c.deflated.size() - z.avail_out);
    return true;
}

}  // namespace

void writePng(const std::filesystem::path& path, int width, int height, int channels,
              const unsigned char* pixels) {
    static constexpr int kColorType[5] = {-1, 0, 4, 2, 6};
    PngFile png(path);
    const unsigned char signature[8] = {137, 80, 78, 71, 13, 10, 26, 10};
    png.bytes(signature, 8);
    png.begin(13, "IHDR");
    png.u32(static_cast<std::uint32_t>(width));
    png.u32(static_cast<std::uint32_t>(height));
    const unsigned char header[5] = {8, static_cast<unsigned char>(kColorType[channels]), 0, 0, 0};
    png.bytes(header, 5);
    png.end();

    // One IDAT chunk, its length written once it is known: zlib's header (deflate, 32 KiB window,
    // a fast level), the chunks' streams, the Adler-32 of all the filtered rows.
    const long lengthAt = png.tell();
    png.begin(0, "IDAT");
    const unsigned char zlibHeader[2] = {0x78, 0x5e};
    png.bytes(zlibHeader, 2);
    std::uint32_t stored = 2;
    const Filtered filtered(pixels, width, channels);
    const int rowsPerChunk = static_cast<int>(std::max<std::size_t>(1, kChunk / filtered.lineBytes()));
    const int chunks = (height + rowsPerChunk - 1) / rowsPerChunk;
    const int group = 4 * static_cast<int>(tbb::this_task_arena::max_concurrency());
    uLong adler = adler32(0, nullptr, 0);
    std::vector<Chunk> done(std::size_t(std::min(group, chunks)));
    std::vector<char> failed(done.size());  // not vector<bool>: threads write neighbouring elements
    for (int first = 0; first < chunks; first += group) {
        const int n = std::min(group, chunks - first);
        tbb::parallel_for(0, n, [&](int i) {
            const int y0 = (first + i) * rowsPerChunk, y1 = std::min(height, y0 + rowsPerChunk);
            failed[std::size_t(i)] = !deflateRows(filtered, y0, y1, first + i == chunks - 1, done[std::size_t(i)]);
        });
        if (std::find(failed.begin(), failed.end(), char(1)) != failed.end()) png.fail();
        for (int i = 0; i < n; ++i) {
            const Chunk& c = done[std::size_t(i)];
            png.bytes(c.deflated.data(), c.deflated.size());
            stored += static_cast<std::uint32_t>(c.deflated.size());
            adler = adler32_combine(adler, c.adler, static_cast<z_off_t>(c.bytes));
        }
    }
    const unsigned char check[4] = {static_cast<unsigned char>(adler >> 24), static_cast<unsigned char>(adler >> 16),
                                    static_cast<unsigned char>(adler >> 8), static_cast<unsigned char>(adler)};
    png.bytes(check, 4);
    stored += 4;
    png.end();
    png.patchLength(lengthAt, stored);
    png.begin(0, "IEND");
    png.end();
    png.close();
}

}  // namespace volt
