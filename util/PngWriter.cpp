#include "util/PngWriter.h"

#include <zlib.h>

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

}  // namespace

void writePng(const std::filesystem::path& path, int width, int height, int channels,
              const unsigned char* pixels) {
    static constexpr int kColorType[5] = {-1, 0, 4, 2, 6};
    const int rowBytes = width * channels;
    PngFile png(path);
    const unsigned char signature[8] = {137, 80, 78, 71, 13, 10, 26, 10};
    png.bytes(signature, 8);
    png.begin(13, "IHDR");
    png.u32(static_cast<std::uint32_t>(width));
    png.u32(static_cast<std::uint32_t>(height));
    const unsigned char header[5] = {8, static_cast<unsigned char>(kColorType[channels]), 0, 0, 0};
    png.bytes(header, 5);
    png.end();

    // One IDAT chunk, its length written once it is known.
    const long lengthAt = png.tell();
    png.begin(0, "IDAT");
    z_stream z{};
    if (deflateInit(&z, 3) != Z_OK) png.fail();
    std::unique_ptr<z_stream, int (*)(z_stream*)> zlib(&z, deflateEnd);
    std::vector<unsigned char> candidate(rowBytes), line(rowBytes + 1), zeros(rowBytes), out(1 << 16);
    std::uint32_t stored = 0;
    auto compress = [&](const unsigned char* data, std::size_t n, int flush) {
        z.next_in = const_cast<unsigned char*>(data), z.avail_in = static_cast<uInt>(n);
        do {
            z.next_out = out.data(), z.avail_out = static_cast<uInt>(out.size());
            if (deflate(&z, flush) == Z_STREAM_ERROR) png.fail();
            const std::size_t produced = out.size() - z.avail_out;
            png.bytes(out.data(), produced);
            stored += static_cast<std::uint32_t>(produced);
        } while (z.avail_out == 0);
    };
    for (int y = 0; y < height; ++y) {
        const unsigned char* row = pixels + std::size_t(y) * rowBytes;
        const unsigned char* above = y > 0 ? row - rowBytes : zeros.data();
        int best = 0;
        long bestSum = -1;
        for (int type = 0; type < 5; ++type) {
            filterRow(row, above, rowBytes, channels, type, candidate.data());
            long sum = 0;
            for (unsigned char b : candidate) sum += std::abs(static_cast<signed char>(b));
            if (bestSum < 0 || sum < bestSum)
                bestSum = sum, best = type, std::copy(candidate.begin(), candidate.end(), line.begin() + 1);
        }
        line[0] = static_cast<unsigned char>(best);
        compress(line.data(), line.size(), Z_NO_FLUSH);
    }
    compress(nullptr, 0, Z_FINISH);
    png.end();
    png.patchLength(lengthAt, stored);
    png.begin(0, "IEND");
    png.end();
    png.close();
}

}  // namespace volt
