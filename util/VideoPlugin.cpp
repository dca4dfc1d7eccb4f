// libvolt_video.so: videos through FFmpeg's libraries - libx264 at CRF 18 (a quality to share),
// libvpx-vp9 at CRF 31 - from sRGB frames converted to BT.709 4:2:0.
#include "util/VideoPlugin.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

#include <algorithm>
#include <cstdio>
#include <string>

namespace {

struct Video {
    AVFormatContext* format = nullptr;
    AVCodecContext* encoder = nullptr;
    AVStream* stream = nullptr;
    SwsContext* convert = nullptr;
    AVFrame* frame = nullptr;
    AVPacket* packet = nullptr;
    int width = 0, height = 0;
    std::int64_t next = 0;
};

int fail(char* err, std::size_t size, const std::string& message) {
    std::snprintf(err, size, "%s", message.c_str());
    return 1;
}

std::string why(int code) {
    char text[AV_ERROR_MAX_STRING_SIZE] = {};
    av_strerror(code, text, sizeof text);
    return text;
}

void release(Video* v) {
    sws_freeContext(v->convert);
    av_frame_free(&v->frame);
    av_packet_free(&v->packet);
    avcodec_free_context(&v->encoder);
    if (v->format) {
        if (v->format->pb) avio_closep(&v->format->pb);
        avformat_free_context(v->format);
    }
    delete v;
}

// Every packet the encoder has ready, into the container.
int drain(Video* v, char* err, std::size_t size) {
    for (;;) {
        const int r = avcodec_receive_packet(v->encoder, v->packet);
        if (r == AVERROR(EAGAIN) || r == AVERROR_EOF) return 0;
        if (r < 0) return fail(err, size, "encoding: " + why(r));
        if (v->packet->duration == 0) v->packet->duration = 1;  // a frame: the last one's length too
        av_packet_rescale_ts(v->packet, v->encoder->time_base, v->stream->time_base);
        v->packet->stream_index = v->stream->index;
        if (const int w = av_interleaved_write_frame(v->format, v->packet); w < 0)
            return fail(err, size, "writing: " + why(w));
    }
}

std::string extensionOf(const char* name) {
    std::string s(name);
    const auto dot = s.rfind('.');
    std::string ext = dot == std::string::npos ? "" : s.substr(dot);
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    return ext;
}

}  // namespace

extern "C" void* volt_video_open(const char* file, const char* name, int width, int height, double fps,
                                 char* err, std::size_t errSize) {
    av_log_set_level(AV_LOG_QUIET);  // the encoders' chatter; errors come back as messages
    if (width % 2 || height % 2 || width < 2 || height < 2) {
        fail(err, errSize,
             "a video's width and height must be even (4:2:0 color), not " + std::to_string(width) + "x" +
                 std::to_string(height));
        return nullptr;
    }
    const bool webm = extensionOf(name) == ".webm";
    // libx264 refuses frames wider or higher than 16384 with "Generic error in an external
    // library"; VP9's limit is 65536.
    if (const int most = webm ? 65536 : 16384; width > most || height > most) {
        fail(err, errSize,
             std::string(webm ? "VP9" : "H.264") + " frames are at most " + std::to_string(most) + " pixels a side, not " +
                 std::to_string(width) + "x" + std::to_string(height) + (webm ? "" : " (.webm takes up to 65536)"));
        return nullptr;
    }
    auto* v = new Video;
    v->width = width, v->height = height;
    auto abandon = [&](const std::string& message) -> void* {
        fail(err, errSize, message);
        release(v);
        return nullptr;
    };
    const AVOutputFormat* container = av_guess_format(nullptr, name, nullptr);
    if (!container) return abandon("no video container for this name");
    if (const int r = avformat_alloc_output_context2(&v->format, container, nullptr, file); r < 0)
        return abandon(why(r));
    const char* codecName = webm ? "libvpx-vp9" : "libx264";
    const AVCodec* codec = avcodec_find_encoder_by_name(codecName);
    if (!codec) return abandon(std::string("FFmpeg has no ") + codecName + " encoder");
    v->stream = avformat_new_stream(v->format, nullptr);
    v->encoder = avcodec_alloc_context3(codec);
    if (!v->stream || !v->encoder) return abandon("out of memory");
    AVCodecContext* e = v->encoder;
    e->width = width, e->height = height;
    e->pix_fmt = AV_PIX_FMT_YUV420P;
    e->framerate = av_d2q(fps, 100000);
    e->time_base = av_inv_q(e->framerate);
    e->color_range = AVCOL_RANGE_MPEG;
    e->colorspace = AVCOL_SPC_BT709, e->color_primaries = AVCOL_PRI_BT709,
    e->color_trc = AVCOL_TRC_IEC61966_2_1;
    if (v->format->oformat->flags & AVFMT_GLOBALHEADER) e->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
    AVDictionary* options = nullptr;
    if (webm) {
        av_dict_set(&options, "crf", "31", 0), av_dict_set(&options, "b", "0", 0);
        av_dict_set(&options, "row-mt", "1", 0), av_dict_set(&options, "cpu-used", "4", 0);
    } else {
        av_dict_set(&options, "crf", "18", 0), av_dict_set(&options, "preset", "medium", 0);
    }
    const int opened = avcodec_open2(e, codec, &options);
    av_dict_free(&options);
    if (opened < 0) {
        char rate[32];
        std::snprintf(rate, sizeof rate, "%g", fps);
        return abandon(std::string(webm ? "the VP9" : "the H.264") + " encoder refuses a " + std::to_string(width) +
                       "x" + std::to_string(height) + " video at " + rate + " frames a second");
    }
    avcodec_parameters_from_context(v->stream->codecpar, e);
    v->stream->time_base = e->time_base;
    v->stream->avg_frame_rate = e->framerate;
    if (!(container->flags & AVFMT_NOFILE))
        if (const int r = avio_open(&v->format->pb, file, AVIO_FLAG_WRITE); r < 0) return abandon(why(r));
    AVDictionary* mux = nullptr;
    if (!webm) av_dict_set(&mux, "movflags", "+faststart", 0);  // playable while it downloads
    const int header = avformat_write_header(v->format, &mux);
    av_dict_free(&mux);
    if (header < 0) return abandon(why(header));
    v->convert =
        sws_getContext(width, height, AV_PIX_FMT_RGB24, width, height, AV_PIX_FMT_YUV420P,
                       SWS_BICUBIC | SWS_ACCURATE_RND | SWS_FULL_CHR_H_INP, nullptr, nullptr, nullptr);
    v->frame = av_frame_alloc();
    v->packet = av_packet_alloc();
    if (!v->convert || !v->frame || !v->packet) return abandon("out of memory");
    sws_setColorspaceDetails(v->convert, sws_getCoefficients(SWS_CS_ITU709), 1,
                             sws_getCoefficients(SWS_CS_ITU709), 0, 0, 1 << 16, 1 << 16);
    v->frame->format = AV_PIX_FMT_YUV420P, v->frame->width = width, v->frame->height = height;
    if (const int r = av_frame_get_buffer(v->frame, 0); r < 0) return abandon(why(r));
    return v;
}

extern "C" int volt_video_add(void* handle, const unsigned char* rgb, char* err, std::size_t errSize) {
    auto* v = static_cast<Video*>(handle);
    if (const int r = av_frame_make_writable(v->frame); r < 0) return fail(err, errSize, why(r));
    const std::uint8_t* planes[1] = {rgb};
    const int strides[1] = {3 * v->width};
    sws_scale(v->convert, planes, strides, 0, v->height, v->frame->data, v->frame->linesize);
    v->frame->pts = v->next++;
    if (const int r = avcodec_send_frame(v->encoder, v->frame); r < 0)
        return fail(err, errSize, "encoding: " + why(r));
    return drain(v, err, errSize);
}

extern "C" int volt_video_close(void* handle, int finish, char* err, std::size_t errSize) {
    auto* v = static_cast<Video*>(handle);
    int status = 0;
    if (finish) {
        avcodec_send_frame(v->encoder, nullptr);  // flush
        status = drain(v, err, errSize);
        if (status == 0)
            if (const int r = av_write_trailer(v->format); r < 0)
                status = fail(err, errSize, "writing: " + why(r));
    }
    release(v);
    return status;
}
