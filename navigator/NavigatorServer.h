#pragma once
// `volt serve`'s HTTP server (cpp-httplib): the page, the scene's outline, edits, the renders'
// tiles as server-sent events, saving and rendering to a file. Every request must carry the
// session's random token (`?token=` or the X-Volt-Token header), as Jupyter's do; it binds to
// 127.0.0.1 unless told otherwise, and no request names a file: it writes only NAME-view.toml and
// NAME-view.png (or .mp4) beside the scene.
//
//   volt::ViewSession session("scene.toml");
//   volt::NavigatorServer server(session, {.port = 8080});
//   std::printf("%s\n", server.address().c_str());   // http://127.0.0.1:8080/?token=...
//   server.listen();                                   // until server.stop()
//
// The API (JSON unless said):
//   GET  /                 the page
//   GET  /api/scene        the outline (navigator/ViewSession.h)
//   POST /api/set          {"set": ["camera.eye=[0, 40, -110]", ...]}: apply, render again -> {"generation":
//   n} GET  /api/events       server-sent events: tile {generation, pass, width, height, x, y, w, h, rgba
//   (base64)},
//                          pass {generation, pass, seconds}, error {generation, message}, progress {done,
//                          total}
//   POST /api/save         -> {"path": ...}
//   POST /api/render       {"animation": false}: the full image (or every frame, as a video) -> {"path",
//   "seconds"}

#include "navigator/ViewRenderer.h"
#include "navigator/ViewSession.h"

#include <memory>
#include <string>
#include <vector>

namespace volt {

struct ServeOptions {
    std::string host = "127.0.0.1";
    int port = 0;       ///< 0: the first free port from 8765
    std::string token;  ///< empty: a new random one
};

/// A new random token: 32 hex digits from std::random_device.
std::string newToken();
/// Whether either token given equals `token`, compared in constant time; an empty one never does.
bool authorized(const std::string& queryToken, const std::string& headerToken, const std::string& token);
/// The assignments of a /api/set body; throws std::invalid_argument "the body must be ..." else.
std::vector<std::string> parseAssignments(const std::string& body);
/// An event as server-sent-events text ("event: tile\ndata: {...}\n\n").
std::string eventText(const ViewEvent& event);
/// Standard base64 of the bytes.
std::string base64(const std::vector<unsigned char>& bytes);

class NavigatorServer {
public:
    /// Binds at once; throws std::runtime_error when the port cannot be had.
    NavigatorServer(ViewSession& session, ServeOptions options);
    ~NavigatorServer();
    int port() const;
    std::string address() const;  ///< the page's URL with the token
    void listen();                ///< serves until stop()
    void stop();

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace volt
