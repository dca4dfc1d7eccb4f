#pragma once
// Writing a video, frame by frame, through FFmpeg's libraries (libvolt_video.so, loaded when the
// first video is opened): H.264 in .mp4, .m4v, .mov or .mkv, VP9 in .webm. Like every output it is
// written to a temporary file beside its name and renamed into place once finished; a video
// abandoned (an error, an exception) leaves nothing behind.
//
//   volt::VideoFile video("flight.mp4", 450, 450, 24.0);
//   video.add(srgbBytes);   // width * height * 3
//   video.finish();

#include <filesystem>
#include <vector>

namespace volt {

/// Whether the name's extension is one VideoFile writes.
bool isVideoFile(const std::filesystem::path& path);

class VideoFile {
public:
    /// Throws std::runtime_error "path: reason" (odd sizes, a missing encoder, an unwritable folder).
    VideoFile(const std::filesystem::path& path, int width, int height, double fps);
    ~VideoFile();
    VideoFile(const VideoFile&) = delete;
    VideoFile& operator=(const VideoFile&) = delete;

    void add(const std::vector<unsigned char>& rgb);
    void finish();

private:
    std::filesystem::path path_, tmp_;
    void* video_ = nullptr;
    std::size_t frameBytes_;
};

}  // namespace volt
