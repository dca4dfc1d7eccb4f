#include "navigator/NavigatorServer.h"

#include "render/Frames.h"
#include "render/SceneError.h"
#include "util/Stopwatch.h"

#include <httplib.h>
#include <nlohmann/json.hpp>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <mutex>
#include <random>
#include <set>
#include <stdexcept>

namespace volt {

extern const char* const kNavigatorPage;  // navigator/page.html, compiled in (Page.cpp.in)

using nlohmann::json;

std::string newToken() {
    std::random_device device;
    std::string token;
    for (int i = 0; i < 4; ++i) {
        char part[9];
        std::snprintf(part, sizeof part, "%08x", device());
        token += part;
    }
    return token;
}

bool authorized(const std::string& queryToken, const std::string& headerToken, const std::string& token) {
    auto same = [&](const std::string& given) {
        if (token.empty() || given.size() != token.size()) return false;
        unsigned char diff = 0;
        for (std::size_t i = 0; i < token.size(); ++i)
            diff |= static_cast<unsigned char>(given[i] ^ token[i]);
        return diff == 0;
    };
    return same(queryToken) || same(headerToken);
}

std::vector<std::string> parseAssignments(const std::string& body) {
    const json j = json::parse(body, nullptr, /*allow_exceptions=*/false);
    if (!j.is_object() || !j.contains("set") || !j["set"].is_array())
        throw std::invalid_argument("the body must be {\"set\": [\"KEY=VALUE\", ...]}");
    std::vector<std::string> out;
    for (const json& a : j["set"]) {
        if (!a.is_string() || a.get<std::string>().find('=') == std::string::npos)
            throw std::invalid_argument("each assignment must be a string \"KEY=VALUE\"");
        out.push_back(a.get<std::string>());
    }
    return out;
}

std::string base64(const std::vector<unsigned char>& bytes) {
    static const char* digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    out.reserve((bytes.size() + 2) / 3 * 4);
    for (std::size_t i = 0; i < bytes.size(); i += 3) {
        const unsigned v = unsigned(bytes[i]) << 16 |
                           (i + 1 < bytes.size() ? unsigned(bytes[i + 1]) << 8 : 0u) |
                           (i + 2 < bytes.size() ? unsigned(bytes[i + 2]) : 0u);
        out += digits[v >> 18 & 63];
        out += digits[v >> 12 & 63];
        out += i + 1 < bytes.size() ? digits[v >> 6 & 63] : '=';
        out += i + 2 < bytes.size() ? digits[v & 63] : '=';
    }
    return out;
}

std::string eventText(const ViewEvent& e) {
    json data{{"generation", e.generation}, {"pass", e.pass}};
    std::string name;
    switch (e.kind) {
    case ViewEvent::Kind::Tile:
        name = "tile";
        data.update({{"width", e.width},
                     {"height", e.height},
                     {"x", e.tile.x0},
                     {"y", e.tile.y0},
                     {"w", e.tile.x1 - e.tile.x0},
                     {"h", e.tile.y1 - e.tile.y0},
                     {"rgba", base64(e.rgba)}});
        break;
    case ViewEvent::Kind::PassDone:
        name = "pass";
        data.update({{"width", e.width}, {"height", e.height}, {"seconds", e.seconds}});
        break;
    case ViewEvent::Kind::Error:
        name = "error";
        data["message"] = e.message;
        break;
    }
    return "event: " + name + "\ndata: " + data.dump() + "\n\n";
}

namespace {

// The events every page receives, numbered; a page's stream takes those after its last.
class EventHub {
public:
    void post(std::string text) {
        {
            std::lock_guard lock(mutex_);
            events_.emplace_back(next_++, std::move(text));
            while (events_.size() > 4096) events_.pop_front();
        }
        ready_.notify_all();
    }
    std::uint64_t head() {
        std::lock_guard lock(mutex_);
        return next_;
    }
    /// The events from `seq` on, waiting up to `wait` for one; seq moves past them.
    std::vector<std::string> take(std::uint64_t& seq, std::chrono::milliseconds wait) {
        std::unique_lock lock(mutex_);
        ready_.wait_for(lock, wait, [&] { return closed_ || next_ > seq; });
        std::vector<std::string> out;
        for (const auto& [n, text] : events_)
            if (n >= seq) out.push_back(text);
        seq = next_;
        return out;
    }
    void close() {
        {
            std::lock_guard lock(mutex_);
            closed_ = true;
        }
        ready_.notify_all();
    }
    bool closed() {
        std::lock_guard lock(mutex_);
        return closed_;
    }

private:
    std::mutex mutex_;
    std::condition_variable ready_;
    std::deque<std::pair<std::uint64_t, std::string>> events_;
    std::uint64_t next_ = 0;
    bool closed_ = false;
};

void reply(httplib::Response& res, int status, const json& body) {
    res.status = status;
    res.set_header("Cache-Control", "no-store");
    res.set_content(body.dump(), "application/json");
}

}  // namespace

struct NavigatorServer::Impl {
    ViewSession& session;
    ServeOptions options;
    std::mutex sessionLock;
    EventHub events;
    std::unique_ptr<ViewRenderer> renderer;
    httplib::Server http;
    int port = 0;
    std::mutex renderToFile;  // one full render to a file at a time
    std::atomic<int> streams{0};  ///< event streams open
    std::set<std::filesystem::path> written;  ///< the images and videos this server wrote, which it may replace
    static constexpr int kWorkers = 160, kMostStreams = 64;

    Impl(ViewSession& s, ServeOptions o) : session(s), options(std::move(o)) {
        if (options.token.empty()) options.token = newToken();
        renderer = std::make_unique<ViewRenderer>(session, sessionLock,
                                                  [this](const ViewEvent& e) { events.post(eventText(e)); });
        routes();
        // httplib's default also sets SO_REUSEPORT, with which a second server could bind the
        // same port and take half its requests: only SO_REUSEADDR (a restart binds at once).
        http.set_socket_options([](socket_t sock) {
            int yes = 1;
            setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
        });
        if (options.port > 0) {
            if (!http.bind_to_port(options.host, options.port))
                throw std::runtime_error("volt serve: cannot listen on " + options.host + ":" +
                                         std::to_string(options.port) +
                                         " (in use, or not an address of this machine)");
            port = options.port;
        } else {
            for (int p = 8765; p < 8865 && port == 0; ++p)
                if (http.bind_to_port(options.host, p)) port = p;
            if (port == 0)
                throw std::runtime_error("volt serve: no free port from 8765 to 8864 on " + options.host +
                                         "; name one with --port");
        }
    }

    void routes() {
        http.set_payload_max_length(1 << 20);  // an edit is a few lines; nothing larger is read
        // A connection holds a worker while it is open: the event streams of open pages, and
        // slow clients. Enough workers that 50 of each leave the page served, and no more
        // streams than kMostStreams (past them, 503).
        http.new_task_queue = [] { return new httplib::ThreadPool(kWorkers); };
        http.set_read_timeout(5, 0);
        http.set_pre_routing_handler([this](const httplib::Request& req, httplib::Response& res) {
            if (authorized(req.get_param_value("token"), req.get_header_value("X-Volt-Token"), options.token))
                return httplib::Server::HandlerResponse::Unhandled;
            reply(res, 403, {{"error", "this address needs the token volt serve printed"}});
            return httplib::Server::HandlerResponse::Handled;
        });
        http.Get("/", [](const httplib::Request&, httplib::Response& res) {
            res.set_header("Cache-Control", "no-store");
            res.set_header("Content-Security-Policy",
                           "default-src 'self'; script-src 'unsafe-inline'; style-src 'unsafe-inline'; "
                           "img-src 'self' data: blob:");
            res.set_content(kNavigatorPage, "text/html; charset=utf-8");
        });
        http.Get("/api/scene", [this](const httplib::Request&, httplib::Response& res) {
            std::lock_guard lock(sessionLock);
            try {
                res.set_header("Cache-Control", "no-store");
                res.set_content(session.outline(), "application/json");
            } catch (const std::exception& e) {
                reply(res, 500, {{"error", e.what()}});
            }
        });
        http.Post("/api/set", [this](const httplib::Request& req, httplib::Response& res) {
            try {
                const std::vector<std::string> assignments = parseAssignments(req.body);
                {
                    std::lock_guard lock(sessionLock);
                    session.set(assignments);
                }
                reply(res, 200, {{"generation", renderer->request()}});
            } catch (const std::exception& e) {
                reply(res, 400, {{"error", e.what()}});
            }
        });
        http.Get("/api/events", [this](const httplib::Request&, httplib::Response& res) {
            res.set_header("Cache-Control", "no-store");
            if (streams.fetch_add(1) >= kMostStreams) {
                --streams;
                return reply(res, 503, {{"error", "too many open views; close one"}});
            }
            auto seq = std::make_shared<std::uint64_t>(events.head());
            res.set_chunked_content_provider(
                "text/event-stream",
                [this, seq](std::size_t offset, httplib::DataSink& sink) {
                    if (offset == 0) return sink.write(": open\n\n", 8);  // the page knows it is connected
                    const std::vector<std::string> batch = events.take(*seq, std::chrono::milliseconds(500));
                    if (events.closed()) {
                        sink.done();
                        return false;
                    }
                    if (batch.empty()) return sink.write(": waiting\n\n", 11);
                    for (const std::string& text : batch)
                        if (!sink.write(text.data(), text.size())) return false;
                    return true;
                },
                [this](bool) { --streams; });
        });
        http.Post("/api/save", [this](const httplib::Request&, httplib::Response& res) {
            try {
                std::lock_guard lock(sessionLock);
                reply(res, 200, {{"path", session.save().string()}});
            } catch (const std::exception& e) {
                reply(res, 400, {{"error", e.what()}});
            }
        });
        http.Post("/api/render", [this](const httplib::Request& req, httplib::Response& res) {
            const json j = json::parse(req.body.empty() ? "{}" : req.body, nullptr, false);
            const bool animation = j.is_object() && j.value("animation", false);
            std::unique_lock busy(renderToFile, std::try_to_lock);
            if (!busy) return reply(res, 409, {{"error", "a render to a file is already running"}});
            try {
                reply(res, 200, renderFile(animation));
            } catch (const std::exception& e) {
                reply(res, 400, {{"error", e.what()}});
            }
        });
    }

    // The full image of the current view (or every frame of the animation, as a video) to a
    // file beside the scene, its progress posted as events.
    json renderFile(bool animation) {
        Stopwatch clock;
        std::vector<SceneDesc> frames;
        std::filesystem::path path;
        double fps = 24.0;
        {
            std::lock_guard lock(sessionLock);
            if (animation && !session.animated()) throw std::invalid_argument("the scene is not animated");
            path = session.outputBeside(animation ? ".mp4" : ".png");
            std::error_code ec;
            if (std::filesystem::exists(path, ec) && !written.count(path))
                throw std::invalid_argument(path.string() +
                                            ": exists and was not written by this volt serve; not replaced");
            frames = animation ? session.frames() : std::vector<SceneDesc>{session.desc()};
            fps = session.framesPerSecond();
        }
        const int last = int(frames.size()) - 1;
        const auto sink = animation ? openFrameSink(path, 0, last, fps) : openImageSink(path);
        std::atomic<std::uint64_t> tiles{0};
        std::atomic<int> frame{0};
        FramesOptions options;
        options.terminalProgress = false;
        options.control.tileDone = [&](const Image&, const TileRect&) {
            if (++tiles % 16 == 0)
                events.post("event: progress\ndata: " +
                            json{{"frame", frame.load()}, {"frames", frames.size()}, {"tiles", tiles.load()}}.dump() +
                            "\n\n");
        };
        options.frameDone = [&](int, int done) {
            frame = done;
            events.post("event: progress\ndata: " + json{{"frame", done}, {"frames", frames.size()}}.dump() + "\n\n");
        };
        renderFrames(0, animation ? last : 0, [&](int f) {
            std::lock_guard lock(sessionLock);
            return session.build(frames[std::size_t(f)]);
        }, *sink, options);
        {
            std::lock_guard lock(sessionLock);
            written.insert(path);
        }
        return {{"path", path.string()}, {"seconds", clock.lap()}};
    }
};

NavigatorServer::NavigatorServer(ViewSession& session, ServeOptions options)
    : impl_(std::make_unique<Impl>(session, std::move(options))) {}

NavigatorServer::~NavigatorServer() { stop(); }  // then the renderer stops before the hub it posts to

int NavigatorServer::port() const { return impl_->port; }

std::string NavigatorServer::address() const {
    return "http://" + impl_->options.host + ":" + std::to_string(impl_->port) +
           "/?token=" + impl_->options.token;
}

void NavigatorServer::listen() {
    impl_->renderer->request();  // the first view, for the first page
    impl_->http.listen_after_bind();
}

void NavigatorServer::stop() {
    impl_->events.close();
    impl_->http.stop();
}

}  // namespace volt
