#include "util/VideoFile.h"

#include "util/AtomicFile.h"
#include "util/Plugin.h"
#include "util/VideoPlugin.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace volt {
namespace fs = std::filesystem;

namespace {

struct Plugin {
    decltype(&volt_video_open) open = nullptr;
    decltype(&volt_video_add) add = nullptr;
    decltype(&volt_video_close) close = nullptr;
};

const Plugin& plugin() {
    static const Plugin p = [] {
        const char* file = "libvolt_video.so";
        void* lib = loadPlugin(file, "the video plugin");
        Plugin q;
        pluginFunction(q.open, lib, file, "volt_video_open");
        pluginFunction(q.add, lib, file, "volt_video_add");
        pluginFunction(q.close, lib, file, "volt_video_close");
        return q;
    }();
    return p;
}

}  // namespace

bool isVideoFile(const fs::path& path) {
    std::string ext = path.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    return ext == ".mp4" || ext == ".m4v" || ext == ".mov" || ext == ".mkv" || ext == ".webm";
}

VideoFile::VideoFile(const fs::path& path, int width, int height, double fps)
    : path_(path), tmp_(temporaryBeside(path)), frameBytes_(std::size_t(width) * height * 3) {
    char err[512] = {};
    video_ = plugin().open(tmp_.c_str(), path.c_str(), width, height, fps, err, sizeof err);
    if (!video_) {
        discardTemporary(tmp_);
        throw std::runtime_error(path.string() + ": " + err);
    }
}

VideoFile::~VideoFile() {
    if (!video_) return;
    char err[512] = {};
    plugin().close(video_, 0, err, sizeof err);
    discardTemporary(tmp_);
}

void VideoFile::add(const std::vector<unsigned char>& rgb) {
    if (rgb.size() != frameBytes_)
        throw std::runtime_error(path_.string() +
                                 ": every frame of a video must have the first frame's size");
    char err[512] = {};
    if (plugin().add(video_, rgb.data(), err, sizeof err))
        throw std::runtime_error(path_.string() + ": " + err);
}

void VideoFile::finish() {
    char err[512] = {};
    void* v = video_;
    video_ = nullptr;
    if (plugin().close(v, 1, err, sizeof err)) {
        discardTemporary(tmp_);
        throw std::runtime_error(path_.string() + ": " + err);
    }
    commitTemporary(tmp_, path_);
}

}  // namespace volt
