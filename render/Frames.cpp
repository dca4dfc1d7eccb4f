#include "render/Frames.h"

#include "util/AtomicFile.h"
#include "util/ImageFiles.h"
#include "util/Stopwatch.h"
#include "util/VideoFile.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <optional>
#include <stdexcept>

namespace volt {
namespace fs = std::filesystem;

FramePattern::FramePattern(const std::string& name) {
    const auto at = name.find('%');
    if (at == std::string::npos) {
        before_ = name;
        return;
    }
    std::size_t i = at + 1;
    while (i < name.size() && std::isdigit(static_cast<unsigned char>(name[i]))) ++i;
    if (i >= name.size() || name[i] != 'd' || i - at > 4 || name.find('%', i) != std::string::npos)
        throw std::invalid_argument(name + ": a frame pattern has one %d or %0Nd (f-%04d.png)");
    width_ = i > at + 1 ? std::stoi(name.substr(at + 1, i - at - 1)) : 0;
    before_ = name.substr(0, at), after_ = name.substr(i + 1), numbered_ = true;
}

std::string FramePattern::at(int frame) const {
    if (!numbered_) return before_;
    std::string n = std::to_string(frame);
    if (int(n.size()) < width_) n.insert(0, width_ - n.size(), '0');
    return before_ + n + after_;
}

namespace {

class ImageSink final : public FrameSink {
public:
    explicit ImageSink(std::function<std::string(int)> name) : name_(std::move(name)) {}
    void add(int frame, const Image& image) override { writeImage(image, name_(frame)); }

private:
    std::function<std::string(int)> name_;
};

// Opened at the first frame, when its size is known.
class VideoSink final : public FrameSink {
public:
    VideoSink(fs::path path, double fps) : path_(std::move(path)), fps_(fps) {}
    void expect(int width, int height) override {
        if (!video_) video_.emplace(path_, width, height, fps_);
    }
    void add(int, const Image& image) override { video_->add(srgbBytes(image)); }
    void finish() override {
        if (video_) video_->finish();
    }

private:
    fs::path path_;
    double fps_;
    std::optional<VideoFile> video_;
};

}  // namespace

std::unique_ptr<FrameSink> openFrameSink(const fs::path& output, int first, int last, double fps) {
    if (isVideoFile(output)) {
        checkDestination(output);
        return std::make_unique<VideoSink>(output, fps);
    }
    FramePattern pattern(output.string());
    if (last > first && !pattern.numbered())
        throw std::invalid_argument(output.string() + ": " + std::to_string(last - first + 1) +
                                    " frames need a numbered name, as frames/f-%04d.png, or a video, as flight.mp4");
    for (int f = first; f <= last; ++f) checkDestination(pattern.at(f));
    isLinearFormat(pattern.at(first));  // a format that can be written
    return std::make_unique<ImageSink>([pattern](int f) { return pattern.at(f); });
}

std::unique_ptr<FrameSink> openImageSink(const fs::path& file) {
    checkDestination(file);
    isLinearFormat(file);
    return std::make_unique<ImageSink>([file](int) { return file.string(); });
}

std::string FramesReport::summary() const {
    if (seconds.size() < 2) return {};
    const auto [lo, hi] = std::minmax_element(seconds.begin(), seconds.end());
    char line[200];
    std::snprintf(line, sizeof line, "%zu frames in %.2f s: %.3f s a frame (%.3f to %.3f; the first %.3f)",
                  seconds.size(), total, total / seconds.size(), *lo, *hi, seconds.front());
    return line;
}

FramesReport renderFrames(int first, int last, const std::function<Scene(int)>& sceneAt, FrameSink& sink,
                          const FramesOptions& options) {
    FramesReport report;
    Stopwatch all;
    for (int f = first; f <= last; ++f) {
        Stopwatch watch;
        const Scene scene = sceneAt(f);
        if (f == first) report.notes = scene.notes, report.details = scene.details;
        sink.expect(scene.image.width, scene.image.height);
        const std::string label = !options.terminalProgress ? std::string()
                                  : options.animated
                                      ? "frame " + std::to_string(f) + " (" + std::to_string(f - first + 1) +
                                            " of " + std::to_string(last - first + 1) + ")"
                                      : "render";
        sink.add(f, render(scene, label, &options.control));
        report.seconds.push_back(watch.lap());
        if (options.frameDone) options.frameDone(f, f - first + 1);
    }
    sink.finish();
    report.total = all.lap();
    return report;
}

}  // namespace volt
