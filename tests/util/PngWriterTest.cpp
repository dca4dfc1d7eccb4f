// PNG files as written in chunks on all threads, read back by libpng (through OpenImageIO) and
// inflated here by zlib: every byte of every pixel there for 1 to 4 channels, at sizes of one
// chunk, of many (more than a group of them), and with rows longer than a chunk; the zlib stream
// one stream whose Adler-32 checks.
#include "TempDir.h"
#include "util/PngWriter.h"

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>
#include <zlib.h>

#include <cstdint>
#include <fstream>
#include <iterator>
#include <random>
#include <vector>

namespace volt {
namespace {

// Smooth ramps (which the filters shrink) with noise in a band (which they do not).
std::vector<unsigned char> pixels(int w, int h, int channels) {
    std::vector<unsigned char> p(std::size_t(w) * h * channels);
    std::mt19937 random(std::uint32_t(w * 31 + h * 7 + channels));
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            for (int c = 0; c < channels; ++c)
                p[(std::size_t(y) * w + x) * channels + c] =
                    static_cast<unsigned char>(y % 5 == 0 ? random() : (x * (c + 1) + y * 3) / 2);
    return p;
}

// The IDAT chunks' data joined, inflated: its size, or -1 where zlib finds the stream bad.
long inflatedBytes(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    const std::vector<unsigned char> d{std::istreambuf_iterator<char>(in), {}};
    std::vector<unsigned char> idat;
    for (std::size_t i = 8; i + 12 <= d.size();) {
        const std::size_t n = std::size_t(d[i]) << 24 | std::size_t(d[i + 1]) << 16 | std::size_t(d[i + 2]) << 8 | d[i + 3];
        if (std::equal(d.begin() + long(i) + 4, d.begin() + long(i) + 8, "IDAT"))
            idat.insert(idat.end(), d.begin() + long(i) + 8, d.begin() + long(i + 8 + n));
        i += 12 + n;
    }
    z_stream z{};
    if (inflateInit(&z) != Z_OK) return -1;
    std::vector<unsigned char> out(1 << 20);
    z.next_in = idat.data(), z.avail_in = static_cast<uInt>(idat.size());
    long total = 0;
    int status = Z_OK;
    while (status == Z_OK) {
        z.next_out = out.data(), z.avail_out = static_cast<uInt>(out.size());
        status = inflate(&z, Z_NO_FLUSH);
        total += long(out.size() - z.avail_out);
    }
    inflateEnd(&z);
    return status == Z_STREAM_END && z.avail_in == 0 ? total : -1;
}

TEST(PngWriter, EveryPixelReadsBackAtEverySizeAndChannelCount) {
    test::TempDir dir;
    // 1500x700 RGB: 59 rows a chunk, 12 chunks; 100000x3: each row longer than a chunk.
    const int sizes[][2] = {{1, 1}, {7, 3}, {333, 200}, {1500, 700}, {100000, 3}};
    for (const auto& [w, h] : sizes)
        for (int channels = 1; channels <= 4; ++channels) {
            SCOPED_TRACE(testing::Message() << w << "x" << h << " channels " << channels);
            const std::vector<unsigned char> p = pixels(w, h, channels);
            const auto file = dir / "out.png";
            writePng(file, w, h, channels, p.data());
            EXPECT_EQ(inflatedBytes(file), long(h) * (long(w) * channels + 1));
            OIIO::ImageSpec config;  // alpha as stored, not multiplied in
            config.attribute("oiio:UnassociatedAlpha", 1);
            auto in = OIIO::ImageInput::open(file.string(), &config);
            ASSERT_TRUE(in);
            const OIIO::ImageSpec& spec = in->spec();
            ASSERT_EQ(spec.width, w);
            ASSERT_EQ(spec.height, h);
            ASSERT_EQ(spec.nchannels, channels);
            std::vector<unsigned char> back(p.size());
            ASSERT_TRUE(in->read_image(0, 0, 0, channels, OIIO::TypeDesc::UINT8, back.data()));
            std::size_t wrong = 0;
            for (std::size_t i = 0; i < p.size(); ++i) wrong += back[i] != p[i];
            EXPECT_EQ(wrong, 0u);
        }
}

}  // namespace
}  // namespace volt
