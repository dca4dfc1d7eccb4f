#pragma once
// The C interface of libvolt_video.so (util/VideoPlugin.cpp, FFmpeg's libraries), which
// util/VideoFile.cpp loads on first use. Functions return 0 (or a handle) on success and
// otherwise write a message into err (at most errSize bytes).

#include <cstddef>

extern "C" {
/// A video at `file`, its container and codec chosen by `nameForFormat`'s extension: H.264 in
/// .mp4, .m4v, .mov, .mkv; VP9 in .webm. Width and height even (4:2:0 chroma). Null on error.
void* volt_video_open(const char* file, const char* nameForFormat, int width, int height, double fps,
                      char* err, std::size_t errSize);
/// One frame: width * height sRGB pixels, 3 bytes each, rows from the top.
int volt_video_add(void* video, const unsigned char* rgb, char* err, std::size_t errSize);
/// finish: the encoder drained and the container's index written; else abandoned. Frees the
/// video either way.
int volt_video_close(void* video, int finish, char* err, std::size_t errSize);
}
