// Videos written through the plugin, decoded here with FFmpeg's libraries: every frame there,
// at the size and rate asked, each frame's color within what 4:2:0 compression keeps; odd sizes
// refused and abandoned videos leaving no file.
#include "TempDir.h"
#include "util/VideoFile.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libswscale/swscale.h>
}

#include <gtest/gtest.h>

#include <cmath>

namespace volt {
namespace {

constexpr int kW = 64, kH = 48, kFrames = 8;

// Frame f: red rising with f, green falling, blue half.
std::vector<unsigned char> frame(int f) {
    std::vector<unsigned char> rgb(kW * kH * 3);
    for (std::size_t i = 0; i < rgb.size(); i += 3)
        rgb[i] = static_cast<unsigned char>(30 * f), rgb[i + 1] = static_cast<unsigned char>(255 - 30 * f),
        rgb[i + 2] = 128;
    return rgb;
}

struct Decoded {
    int width = 0, height = 0, frames = 0;
    double fps = 0.0;
    std::vector<std::array<double, 3>> meanRgb;
};

Decoded decode(const std::filesystem::path& path) {
    Decoded out;
    AVFormatContext* format = nullptr;
    if (avformat_open_input(&format, path.c_str(), nullptr, nullptr) < 0) return out;
    avformat_find_stream_info(format, nullptr);
    const int s = av_find_best_stream(format, AVMEDIA_TYPE_VIDEO, -1, -1, nullptr, 0);
    const AVCodec* codec = avcodec_find_decoder(format->streams[s]->codecpar->codec_id);
    AVCodecContext* decoder = avcodec_alloc_context3(codec);
    avcodec_parameters_to_context(decoder, format->streams[s]->codecpar);
    avcodec_open2(decoder, codec, nullptr);
    out.width = decoder->width, out.height = decoder->height;
    out.fps = av_q2d(format->streams[s]->avg_frame_rate);
    AVPacket* packet = av_packet_alloc();
    AVFrame* picture = av_frame_alloc();
    std::vector<unsigned char> rgb(std::size_t(out.width) * out.height * 3);
    auto take = [&] {
        while (avcodec_receive_frame(decoder, picture) == 0) {
            SwsContext* c =
                sws_getContext(picture->width, picture->height, AVPixelFormat(picture->format), out.width,
                               out.height, AV_PIX_FMT_RGB24, SWS_BICUBIC, nullptr, nullptr, nullptr);
            sws_setColorspaceDetails(c, sws_getCoefficients(SWS_CS_ITU709), 0,
                                     sws_getCoefficients(SWS_CS_ITU709), 1, 0, 1 << 16, 1 << 16);
            std::uint8_t* planes[1] = {rgb.data()};
            const int strides[1] = {3 * out.width};
            sws_scale(c, picture->data, picture->linesize, 0, picture->height, planes, strides);
            sws_freeContext(c);
            std::array<double, 3> mean{0, 0, 0};
            for (std::size_t i = 0; i < rgb.size(); ++i) mean[i % 3] += rgb[i];
            for (double& m : mean) m /= double(out.width) * out.height;
            out.meanRgb.push_back(mean);
            ++out.frames;
        }
    };
    while (av_read_frame(format, packet) >= 0) {
        if (packet->stream_index == s) avcodec_send_packet(decoder, packet), take();
        av_packet_unref(packet);
    }
    avcodec_send_packet(decoder, nullptr), take();
    av_frame_free(&picture);
    av_packet_free(&packet);
    avcodec_free_context(&decoder);
    avformat_close_input(&format);
    return out;
}

TEST(VideoFile, EveryFrameAtItsSizeRateAndColor) {
    test::TempDir dir;
    for (const char* name : {"clip.mp4", "clip.webm"}) {
        VideoFile video(dir / name, kW, kH, 12.0);
        for (int f = 0; f < kFrames; ++f) video.add(frame(f));
        video.finish();
        const Decoded d = decode(dir / name);
        EXPECT_EQ(d.width, kW) << name;
        EXPECT_EQ(d.height, kH) << name;
        EXPECT_NEAR(d.fps, 12.0, 1e-9) << name;
        ASSERT_EQ(d.frames, kFrames) << name;
        for (int f = 0; f < kFrames; ++f) {
            const std::vector<unsigned char> want = frame(f);
            for (int c = 0; c < 3; ++c) EXPECT_NEAR(d.meanRgb[f][c], want[c], 4.0) << name << " frame " << f;
        }
    }
}

TEST(VideoFile, OddSizesAndAbandonedVideosLeaveNoFile) {
    test::TempDir dir;
    try {
        VideoFile odd(dir / "odd.mp4", 65, 48, 24.0);
        ADD_FAILURE() << "an odd width was taken";
    } catch (const std::runtime_error& e) {
        EXPECT_EQ(std::string(e.what()),
                  (dir / "odd.mp4").string() +
                      ": a video's width and height must be even (4:2:0 color), not 65x48");
    }
    {
        VideoFile abandoned(dir / "gone.mp4", kW, kH, 24.0);
        abandoned.add(frame(0));
    }
    EXPECT_TRUE(std::filesystem::is_empty(dir.path())) << "a temporary or a partial video was left";
    EXPECT_TRUE(isVideoFile("a/b.MP4"));
    EXPECT_FALSE(isVideoFile("a/b.png"));
}

}  // namespace
}  // namespace volt
