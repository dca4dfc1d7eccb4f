// The navigator's own logic: the token, request bodies, events, the preview, edits that are all
// or none, saving, the document's text, cancellation of stale renders and tiles that are the
// render's own pixels - and the HTTP server refusing requests without the token.
#include "../render/SceneFixture.h"
#include "navigator/NavigatorServer.h"
#include "navigator/ViewRenderer.h"
#include "navigator/ViewSession.h"
#include "render/SceneBuild.h"
#include "render/SceneFile.h"
#include "render/Renderer.h"
#include "render/SceneError.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <gtest/gtest.h>
#include <httplib.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <condition_variable>
#include <fstream>
#include <map>
#include <thread>

namespace volt {
namespace {

const std::string kScene = R"([image]
width = 96
height = 64
samples = 4
[camera]
eye = [0, 30, -90]
look_at = [0, 0, 0]
[[light]]
position = [50, 100, -80]
[[object]]
name = "ball"
volume = "sphere.vdb"
material = { color = [0.9, 0.6, 0.3], reflection = 0.2 }
[[object]]
shape = "plane"
point = [0, -20, 0]
normal = [0, 1, 0]
)";

TEST(Navigator, TheTokenMustMatchExactly) {
    const std::string token = newToken();
    EXPECT_EQ(token.size(), 32u);
    EXPECT_NE(token, newToken());
    EXPECT_TRUE(authorized(token, "", token));
    EXPECT_TRUE(authorized("", token, token));
    EXPECT_FALSE(authorized("", "", token));
    EXPECT_FALSE(authorized(token.substr(0, 31), "", token));
    EXPECT_FALSE(authorized(token + "0", "", token));
    std::string wrong = token;
    wrong[5] = wrong[5] == 'a' ? 'b' : 'a';
    EXPECT_FALSE(authorized(wrong, wrong, token));
    EXPECT_FALSE(authorized("", "", ""));  // no token set lets no one in
}

TEST(Navigator, RequestBodiesAreCheckedAndEventsAreServerSentText) {
    EXPECT_EQ(parseAssignments(R"({"set": ["camera.fov=30", "object.1.isovalue=0.4"]})"),
              (std::vector<std::string>{"camera.fov=30", "object.1.isovalue=0.4"}));
    EXPECT_TRUE(parseAssignments(R"({"set": []})").empty());
    for (const char* bad : {"", "{", "[]", R"({"sets": []})", R"({"set": [1]})", R"({"set": ["no equals"]})"})
        EXPECT_THROW(parseAssignments(bad), std::invalid_argument) << bad;
    EXPECT_EQ(base64({}), "");
    EXPECT_EQ(base64({'f'}), "Zg==");
    EXPECT_EQ(base64({'f', 'o'}), "Zm8=");
    EXPECT_EQ(base64({'f', 'o', 'o'}), "Zm9v");
    EXPECT_EQ(base64({'f', 'o', 'o', 'b', 'a', 'r'}), "Zm9vYmFy");
    ViewEvent tile;
    tile.generation = 7, tile.pass = 1, tile.width = 10, tile.height = 8, tile.tile = {2, 3, 4, 4};
    tile.rgba = {1, 2, 3, 255, 4, 5, 6, 255};
    const std::string text = eventText(tile);
    ASSERT_EQ(text.rfind("event: tile\ndata: ", 0), 0u);
    ASSERT_EQ(text.substr(text.size() - 2), "\n\n");
    const auto j = nlohmann::json::parse(text.substr(18));
    EXPECT_EQ(j["generation"], 7);
    EXPECT_EQ(j["x"], 2);
    EXPECT_EQ(j["w"], 2);
    EXPECT_EQ(j["h"], 1);
    EXPECT_EQ(j["rgba"], base64(tile.rgba));
}

TEST(Navigator, ThePreviewIsAQuarterWithOneSampleAndNoBounces) {
    test::SphereScene s;
    ViewSession session(s.scene(kScene));
    const SceneDesc p = previewOf(session.desc());
    EXPECT_EQ(p.image.width, 24);
    EXPECT_EQ(p.image.height, 16);
    EXPECT_EQ(p.image.samples, 1);
    EXPECT_EQ(p.render.maxDepth, 0);
    EXPECT_EQ(p.camera.eye, session.desc().camera.eye);
}

TEST(Navigator, EditsAreAllOrNoneAndSavedBesideTheScene) {
    test::SphereScene s;
    const auto file = s.scene(kScene);
    ViewSession session(file);
    session.set({"camera.eye=[10, 20, -80]", "object.ball.material.color=[1, 0, 0]"});
    EXPECT_EQ(session.desc().camera.eye, Vec3(10, 20, -80));
    EXPECT_EQ(session.desc().objects[0].material.color, Vec3(1, 0, 0));
    // The second is out of range: neither applies.
    EXPECT_THROW(session.set({"camera.fov=50", "image.width=0"}), SceneError);
    EXPECT_EQ(session.desc().camera.fovDegrees, 40.0);
    EXPECT_EQ(session.desc().image.width, 96);
    EXPECT_THROW(session.set({"object.9.isovalue=0.3"}), SceneError);
    // KEY= removes a key: the isovalue goes with the isosurface, the default color comes back.
    session.set({"object.1.isovalue=0.3"});
    EXPECT_THROW(session.set({"object.1.mode=\"mip\""}), SceneError);  // 'isovalue' is for isosurfaces
    session.set({"object.1.mode=\"mip\"", "object.1.isovalue=", "object.1.material.color="});
    EXPECT_EQ(session.desc().objects[0].kind, "mip");
    EXPECT_EQ(session.desc().objects[0].material.color, Material{}.color);
    session.set({"object.1.mode=", "object.1.material.color=[1, 0, 0]"});
    EXPECT_EQ(session.desc().objects[0].kind, "isosurface");
    EXPECT_EQ(session.desc().camera.eye, Vec3(10, 20, -80));

    const auto saved = session.save();
    EXPECT_EQ(saved, file.parent_path() / "scene-view.toml");
    const SceneDesc again = loadSceneDesc(saved);
    EXPECT_EQ(again.camera.eye, Vec3(10, 20, -80));
    EXPECT_EQ(again.objects[0].material.color, Vec3(1, 0, 0));
    EXPECT_EQ(again.objects.size(), 2u);
    EXPECT_NO_THROW(session.save());  // its own file is replaced
    std::ofstream(saved) << "# the user's own\n";
    EXPECT_THROW(session.save(), SceneError);
    std::ifstream in(saved);
    std::string first;
    std::getline(in, first);
    EXPECT_EQ(first, "# the user's own");
}

TEST(Navigator, AnAnimatedDocumentKeepsItsKeysInItsText) {
    test::SphereScene s;
    const auto file = s.scene(R"([animation]
frames = 11
[camera]
eye = { keys = [[0, [0, 0, -100]], [10, [100, 0, -100]]], interpolation = "linear" }
fov = { keys = [[0, 20], [5, 60], [10, 20]] }
[[object]]
volume = "sphere.vdb"
)");
    SceneDocument doc(file);
    doc.frame(3);
    const auto saved = s.dir().write("saved.toml", doc.text());
    SceneDocument copy(saved);
    EXPECT_EQ(copy.frames(), 11);
    for (int f : {0, 4, 7, 10}) {
        EXPECT_EQ(copy.frame(f).camera.eye, doc.frame(f).camera.eye) << f;
        EXPECT_EQ(copy.frame(f).camera.fovDegrees, doc.frame(f).camera.fovDegrees) << f;
    }
    // A value set by hand is no longer animated.
    doc.set({"camera.fov=33"}, 0);
    EXPECT_EQ(doc.frame(8).camera.fovDegrees, 33.0);
    EXPECT_EQ(SceneDocument(s.dir().write("edited.toml", doc.text())).frame(8).camera.fovDegrees, 33.0);
}

// Two views asked for at once: the first stops (its full pass never finishes), the second
// finishes both passes, and its full pass's tiles, put together, are byte for byte the image a
// render of the same description writes.
TEST(Navigator, AStaleViewStopsAndTheTilesAreTheRendersPixels) {
    test::SphereScene s;
    ViewSession session(s.scene(kScene));
    std::mutex lock, seen;
    std::condition_variable changed;
    std::map<std::pair<std::uint64_t, int>, int> passes;
    std::vector<unsigned char> assembled(96 * 64 * 4, 0);
    int covered = 0;
    ViewRenderer renderer(session, lock, [&](const ViewEvent& e) {
        std::lock_guard guard(seen);
        if (e.kind == ViewEvent::Kind::PassDone) ++passes[{e.generation, e.pass}];
        if (e.kind == ViewEvent::Kind::Tile && e.generation == 2 && e.pass == 1) {
            std::size_t i = 0;
            for (int y = e.tile.y0; y < e.tile.y1; ++y)
                for (int x = e.tile.x0; x < e.tile.x1; ++x, i += 4) {
                    std::copy_n(&e.rgba[i], 4, &assembled[(std::size_t(y) * 96 + x) * 4]);
                    ++covered;
                }
        }
        changed.notify_all();
    });
    {
        std::lock_guard guard(lock);
        session.set({"camera.eye=[0, 60, -80]"});
    }
    EXPECT_EQ(renderer.request(), 1u);
    EXPECT_EQ(renderer.request(), 2u);
    {
        std::unique_lock guard(seen);
        ASSERT_TRUE(changed.wait_for(guard, std::chrono::seconds(60), [&] {
            return passes.count({2, 1}) > 0;
        }));
    }
    EXPECT_EQ(passes.count({1, 1}), 0u);
    EXPECT_EQ((passes[{2, 0}]), 1);
    EXPECT_EQ(covered, 96 * 64);

    const Image image = render(buildScene(session.desc()), "");
    const std::vector<unsigned char> rgb = srgbBytes(image);
    int differ = 0;
    for (std::size_t p = 0; p < std::size_t(96 * 64); ++p)
        for (int c = 0; c < 3; ++c) differ += assembled[p * 4 + c] != rgb[p * 3 + c];
    EXPECT_EQ(differ, 0);
}

TEST(Navigator, TheServerRefusesRequestsWithoutTheToken) {
    test::SphereScene s;
    ViewSession session(s.scene(kScene));
    NavigatorServer server(session, {.port = 0, .token = "0123456789abcdef0123456789abcdef"});
    // Another server beside it takes the next port: never the same one.
    NavigatorServer other(session, {.port = 0, .token = "ffffffffffffffffffffffffffffffff"});
    EXPECT_NE(other.port(), server.port());
    std::thread serving([&] { server.listen(); });
    struct Stop {  // also when an assertion ends the test early
        NavigatorServer& server;
        std::thread& thread;
        ~Stop() { server.stop(), thread.join(); }
    } stop{server, serving};
    httplib::Client client("127.0.0.1", server.port());
    for (int tries = 0; tries < 100 && !client.Get("/api/scene"); ++tries)
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    EXPECT_EQ(client.Get("/api/scene")->status, 403);
    EXPECT_EQ(client.Get("/")->status, 403);
    EXPECT_EQ(client.Get("/?token=0123456789abcdef0123456789abcdee")->status, 403);
    EXPECT_EQ(client.Get("/../scene.toml?token=0123456789abcdef0123456789abcdef")->status, 404);
    const auto page = client.Get("/?token=0123456789abcdef0123456789abcdef");
    EXPECT_EQ(page->status, 200);
    EXPECT_NE(page->body.find("<canvas id=\"view\""), std::string::npos);
    const httplib::Headers token{{"X-Volt-Token", "0123456789abcdef0123456789abcdef"}};
    const auto outline = client.Get("/api/scene", token);
    ASSERT_EQ(outline->status, 200);
    const auto j = nlohmann::json::parse(outline->body);
    EXPECT_EQ(j["objects"].size(), 2u);
    EXPECT_EQ(j["objects"][0]["name"], "ball");
    EXPECT_EQ(j["objects"][0]["histogram"]["counts"].size(), 64u);
    EXPECT_EQ(client.Post("/api/set", token, "{\"set\": 3}", "application/json")->status, 400);
    const auto bad = client.Post("/api/set", token, R"({"set": ["image.width=-5"]})", "application/json");
    EXPECT_EQ(bad->status, 400);
    EXPECT_NE(bad->body.find("width"), std::string::npos) << bad->body;
    EXPECT_EQ(client.Post("/api/set", token, R"({"set": ["camera.fov=35"]})", "application/json")->status,
              200);
}

TEST(Navigator, ARefusedEditLeavesTheSessionAsItWas) {
    test::SphereScene s;
    const auto file = s.scene(kScene);
    ViewSession session(file);
    // A key of no table: refused, and no [foo] left behind for every later edit to fail on.
    EXPECT_THROW(session.set({"foo.bar=1"}), SceneError);
    EXPECT_EQ(session.outline().find("\"foo\""), std::string::npos);
    session.set({"camera.fov=35"});
    EXPECT_EQ(session.desc().camera.fovDegrees, 35.0);
    // A file that is not a volume: refused before it is kept, so the scene still builds.
    std::ofstream(file.parent_path() / "notes.vdb") << "not a volume";
    EXPECT_THROW(session.set({"object.1.volume=\"notes.vdb\""}), SceneError);
    EXPECT_NO_THROW(session.build(session.desc()));
    EXPECT_NO_THROW(session.outline());
    EXPECT_NO_THROW(loadSceneDesc(session.save()));
}

// A server of the scene on a free port, serving on its own thread until the end of the scope.
struct Serving {
    NavigatorServer server;
    std::thread thread;
    Serving(ViewSession& session, const std::string& token)
        : server(session, {.port = 0, .token = token}), thread([this] { server.listen(); }) {}
    ~Serving() { server.stop(), thread.join(); }
};

TEST(Navigator, ThePageIsServedUnderFiftyStreamsAndFiftySlowClients) {
    test::SphereScene s;
    ViewSession session(s.scene(kScene));
    const std::string token = "0123456789abcdef0123456789abcdef";
    Serving serving(session, token);
    const int port = serving.server.port();
    httplib::Client client("127.0.0.1", port);
    for (int tries = 0; tries < 100 && !client.Get("/?token=" + token); ++tries)
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    // 50 pages' event streams, held open, and 50 connections that send a header line a second.
    std::vector<int> sockets;
    auto connectTo = [&] {
        const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
        sockaddr_in address{};
        address.sin_family = AF_INET;
        address.sin_port = htons(std::uint16_t(port));
        address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
        EXPECT_EQ(::connect(fd, reinterpret_cast<sockaddr*>(&address), sizeof address), 0);
        sockets.push_back(fd);
        return fd;
    };
    for (int i = 0; i < 50; ++i) {
        const std::string request = "GET /api/events?token=" + token + " HTTP/1.1\r\nHost: x\r\n\r\n";
        EXPECT_GT(::send(connectTo(), request.data(), request.size(), 0), 0);
    }
    for (int i = 0; i < 50; ++i) EXPECT_GT(::send(connectTo(), "GET / HTTP/1.1\r\n", 16, 0), 0);
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    for (int i = 50; i < 100; ++i) ::send(sockets[std::size_t(i)], "X-Slow: 1\r\n", 11, 0);
    const auto start = std::chrono::steady_clock::now();
    httplib::Client fresh("127.0.0.1", port);
    fresh.set_read_timeout(10, 0);
    const auto page = fresh.Get("/?token=" + token);
    ASSERT_TRUE(page);
    EXPECT_EQ(page->status, 200);
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 2.0);
    const auto scene = fresh.Get("/api/scene", {{"X-Volt-Token", token}});
    ASSERT_TRUE(scene);
    EXPECT_EQ(scene->status, 200);
    for (int fd : sockets) ::close(fd);
}

TEST(Navigator, RenderingTheViewReplacesOnlyWhatThisServerWrote) {
    test::SphereScene s;
    const auto file = s.scene(kScene);
    ViewSession session(file);
    const std::string token = "0123456789abcdef0123456789abcdef";
    Serving serving(session, token);
    httplib::Client client("127.0.0.1", serving.server.port());
    const httplib::Headers auth{{"X-Volt-Token", token}};
    for (int tries = 0; tries < 100 && !client.Get("/api/scene", auth); ++tries)
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    const auto view = file.parent_path() / "scene-view.png";
    std::ofstream(view) << "the user's own";
    const auto refused = client.Post("/api/render", auth, "{}", "application/json");
    ASSERT_TRUE(refused);
    EXPECT_EQ(refused->status, 400);
    EXPECT_NE(refused->body.find("was not written by this volt serve"), std::string::npos) << refused->body;
    EXPECT_EQ(std::filesystem::file_size(view), 14u);
    std::filesystem::remove(view);
    EXPECT_EQ(client.Post("/api/render", auth, "{}", "application/json")->status, 200);
    EXPECT_EQ(client.Post("/api/render", auth, "{}", "application/json")->status, 200);  // its own, replaced
    EXPECT_GT(std::filesystem::file_size(view), 14u);
}

}  // namespace
}  // namespace volt
