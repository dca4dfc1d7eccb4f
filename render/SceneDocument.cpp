#include "render/SceneDocument.h"
#include "render/SceneFile.h"

#include "render/SceneError.h"
#include "render/TomlReader.h"
#include "util/InputChecks.h"
#include "util/WholeFile.h"

#include <cmath>
#include <sstream>

namespace volt {
namespace fs = std::filesystem;

// Where an animated value lies (a table's key or an array's element) and its keys.
struct SceneDocument::Site {
    std::string path;  ///< "camera.eye", for messages
    toml::table* table = nullptr;
    std::string key;
    toml::array* array = nullptr;
    std::size_t index = 0;
    std::vector<double> frames;
    std::vector<std::unique_ptr<toml::node>> values;  ///< each key's value
    std::optional<Track> track;                       ///< numbers: interpolated, else held
    bool integers = true;                             ///< every number an integer: so are the frames'
    std::string interpolation = "smooth";             ///< as asked for: smooth, linear or cyclic
};

namespace {

std::unique_ptr<toml::node> copyOf(const toml::node& n) {
    return n.visit([](const auto& v) -> std::unique_ptr<toml::node> {
        return std::make_unique<std::remove_cvref_t<decltype(v)>>(v);
    });
}

// A number or an array of them (nested) as a list of numbers, and its shape ("[n,n,n]"); false
// for anything else.
bool flatten(const toml::node& n, std::vector<double>& out, std::string& shape, bool& integers) {
    if (n.is_integer() || n.is_floating_point()) {
        out.push_back(*n.value<double>());
        integers = integers && n.is_integer();
        shape += 'n';
        return true;
    }
    const toml::array* a = n.as_array();
    if (!a || a->empty()) return false;
    shape += '[';
    for (const toml::node& e : *a)
        if (!flatten(e, out, shape, integers)) return false;
    shape += ']';
    return true;
}

// An array shaped as `like`, its numbers taken from v in order.
toml::array rebuilt(const toml::array& like, const std::vector<double>& v, std::size_t& i, bool integers) {
    toml::array out;
    for (const toml::node& e : like) {
        if (const toml::array* sub = e.as_array())
            out.push_back(rebuilt(*sub, v, i, integers));
        else if (integers)
            out.push_back(static_cast<int64_t>(std::llround(v[i++])));
        else
            out.push_back(v[i++]);
    }
    return out;
}

template <typename T>
void place(toml::table* table, const std::string& key, toml::array* array, std::size_t index, T&& value) {
    if (table)
        table->insert_or_assign(key, std::forward<T>(value));
    else
        array->replace(array->cbegin() + std::ptrdiff_t(index), std::forward<T>(value));
}

std::vector<std::string> split(const std::string& s, char sep) {
    std::vector<std::string> out(1);
    for (char c : s) {
        if (c == sep)
            out.emplace_back();
        else
            out.back().push_back(c);
    }
    return out;
}

std::string quoted(const std::string& s) {
    std::string out = "\"";
    for (char c : s) {
        if (c == '"' || c == '\\') out += '\\';
        if (static_cast<unsigned char>(c) >= 0x20) out += c;
    }
    return out + "\"";
}

[[noreturn]] void raiseSceneError(const std::string& message) { throw SceneError(message); }

// toml++'s syntax error in Volt's words: without its "Error while parsing X: " and with "found"
// for its "saw" ("expected value, saw '\n'": "expected a value, found the line's end").
std::string tomlWords(std::string_view description) {
    std::string text(description);
    if (text.rfind("Error while parsing ", 0) == 0)
        if (const std::size_t colon = text.find(": "); colon != std::string::npos) text = text.substr(colon + 2);
    for (const auto& [from, to] : {std::pair<std::string, std::string>{"saw '\\n'", "found the line's end"},
                                   {"expected value", "expected a value"},
                                   {", saw ", ", found "}})
        if (const std::size_t at = text.find(from); at != std::string::npos) text.replace(at, from.size(), to);
    return text;
}

}  // namespace

SceneDocument::SceneDocument(const fs::path& path, const std::vector<std::string>& overrides) : file_(path) {
    const std::string file = path.string();
    if (const std::string why = notAFile(path); !why.empty())
        throw SceneError(file + ": " + (why == "no such file" ? "no such scene file" : why));
    std::error_code ec;
    if (fs::file_size(path, ec) > (64u << 20)) throw SceneError(file + ": more than 64 MiB, too large for a scene");
    parse(readWholeFile(path, raiseSceneError), overrides);
}

SceneDocument::SceneDocument(const fs::path& path, const std::string& text, const std::vector<std::string>& overrides)
    : file_(path) {
    if (text.size() > (64u << 20)) throw SceneError(path.string() + ": more than 64 MiB, too large for a scene");
    parse(text, overrides);
}

void SceneDocument::parse(const std::string& text, const std::vector<std::string>& overrides) {
    const std::string file = file_.string();
    refuseDeepKeys(text, file);
    try {
        root_ = toml::parse(text, file);
    } catch (const toml::parse_error& e) {
        throw SceneError(TomlReader::where(file, e.source()) + tomlWords(e.description()));
    }
    for (const std::string& o : overrides) override(o);

    if (const toml::node* n = root_.get("animation")) {
        if (!n->is_table())
            TomlReader(root_, file, "scene:").fail(*n, "'animation' must be a table [animation]");
        TomlReader r(*n->as_table(), file, "[animation]");
        frames_ = r.integer("frames", 0);
        fps_ = r.number("fps", fps_);
        if (frames_ < 1 || frames_ > 1000000) r.failTable("frames must be between 1 and 1000000");
        if (!(fps_ > 0.0 && fps_ <= 1000.0)) r.failTable("fps must be between 0 and 1000");
        r.finish();
        root_.erase("animation");
        animated_ = true;
    }
    findSites(root_, "");

    if (toml::table* camera = root_["camera"].as_table(); camera && camera->get("follow")) {
        TomlReader r(*camera, file, "[camera]");
        follow_ = r.boolean("follow", false);
        if (follow_) {
            if (const toml::node* at = camera->get("look_at"))
                r.fail(*at, "'look_at' and 'follow' both aim the camera; give one");
            bool eyeAnimated = false;
            for (const auto& s : sites_) eyeAnimated |= s->path == "camera.eye" && s->track;
            if (!eyeAnimated)
                r.fail(*camera->get("follow"),
                       "'follow' looks along the eye's path: animate 'eye' with keys");
        }
        camera->erase("follow");
    }
    if (toml::table* camera = root_["camera"].as_table(); camera && camera->get("orbit")) {
        TomlReader r(*camera, file, "[camera]");
        const toml::node* node = camera->get("orbit");
        if (!node->is_table()) r.fail(*node, "orbit is { center = [x, y, z], radius = R, height = H, degrees = D }");
        if (const toml::node* eye = camera->get("eye")) r.fail(*eye, "'eye' and 'orbit' both place the eye; give one");
        for (const auto& s : sites_)
            if (s->path == "camera.eye") r.fail(*node, "'orbit' places the eye; it is not animated with keys too");
        if (follow_) r.fail(*node, "'orbit' and 'follow' both aim the camera; give one");
        TomlReader o(*node->as_table(), file, "orbit");
        Orbit orbit;
        orbit.center = o.vec3("center", orbit.center);
        orbit.radius = o.number("radius", orbit.radius);
        orbit.height = o.number("height", orbit.height);
        orbit.degrees = o.number("degrees", orbit.degrees);
        orbit.start = o.number("start", orbit.start);
        if (!(orbit.radius > 0.0)) o.failKey("radius", "an orbit's radius must be positive");
        o.finish();
        orbit.lookAtCenter = camera->get("look_at") == nullptr;
        orbit_ = orbit;
        camera->erase("orbit");
    }
}

SceneDocument::~SceneDocument() = default;

void SceneDocument::findSites(toml::table& table, const std::string& path) {
    for (auto&& [k, n] : table) {
        const std::string key(k.str()), here = path.empty() ? key : path + "." + key;
        if (toml::table* t = n.as_table()) {
            if (t->get("keys"))
                addSite(n, here, &table, key, nullptr, 0);
            else
                findSites(*t, here);
        } else if (toml::array* a = n.as_array()) {
            for (std::size_t i = 0; i < a->size(); ++i) {
                toml::table* e = (*a)[i].as_table();
                if (!e) continue;
                const std::string item = here + "." + std::to_string(i + 1);
                if (e->get("keys"))
                    addSite((*a)[i], item, nullptr, "", a, i);
                else
                    findSites(*e, item);
            }
        }
    }
}

void SceneDocument::addSite(toml::node& keyed, const std::string& path, toml::table* table,
                            const std::string& key, toml::array* array, std::size_t index) {
    const std::string file = file_.string();
    TomlReader r(*keyed.as_table(), file, "'" + path + "'");
    if (!animated_) r.failTable("'keys' animate a value: the file needs an [animation] table with 'frames'");
    auto site = std::make_unique<Site>();
    site->path = path, site->table = table, site->key = key, site->array = array, site->index = index;
    const toml::node* keysNode = r.node("keys");
    site->interpolation = r.choice("interpolation", "smooth", {"smooth", "linear", "cyclic"});
    const bool smooth = site->interpolation != "linear";
    r.finish();
    const toml::array* keys = keysNode->as_array();
    if (!keys || keys->empty()) r.fail(*keysNode, "keys must be [[frame, value], ...]");
    std::vector<std::vector<double>> numbers;
    std::string firstShape;
    for (const toml::node& e : *keys) {
        const toml::array* pair = e.as_array();
        if (!pair || pair->size() != 2 || !(*pair)[0].value<double>() || (*pair)[0].is_boolean())
            r.fail(e, "each key is [frame, value]");
        const double frame = *(*pair)[0].value<double>();
        if (!(frame >= 0.0 && frame <= frames_ - 1))
            r.fail((*pair)[0], "frame " + std::to_string(frame) + " is not in the animation's frames (0 to " +
                                   std::to_string(frames_ - 1) + ")");
        if (!site->frames.empty() && !(frame > site->frames.back()))
            r.fail((*pair)[0], "key frames must increase");
        const toml::node& value = (*pair)[1];
        if (value.is_table()) r.fail(value, "a key's value is a number, an array, a string or a boolean");
        std::vector<double> flat;
        std::string shape;
        const bool numeric = flatten(value, flat, shape, site->integers);
        for (double x : flat)
            if (!std::isfinite(x)) r.fail(value, "a key's value must be finite");
        if (site->values.empty())
            firstShape = numeric ? shape : "";
        else if ((numeric ? shape : "") != firstShape || value.type() != site->values.front()->type())
            r.fail(value, "every key's value must have the first key's type and shape");
        if (!numeric && value.is_array()) r.fail(value, "an array of keys must hold numbers");
        site->frames.push_back(frame);
        site->values.push_back(copyOf(value));
        if (numeric) numbers.push_back(std::move(flat));
    }
    if (!firstShape.empty())
        site->track.emplace(site->frames, std::move(numbers),
                            smooth ? Track::Interpolation::Smooth : Track::Interpolation::Linear,
                            site->interpolation == "cyclic" ? double(frames_) : 0.0);
    sites_.push_back(std::move(site));
}

SceneDocument::Written SceneDocument::override(const std::string& assignment) {
    const std::string at = "--set " + plain(assignment, 200);
    if (assignment.find_first_of("\n\r") != std::string::npos)
        throw SceneError(at + ": an assignment is one line (KEY=VALUE); give each its own --set");
    const auto eq = assignment.find('=');
    const std::vector<std::string> parts = split(assignment.substr(0, eq == std::string::npos ? 0 : eq), '.');
    if (eq == std::string::npos || std::find(parts.begin(), parts.end(), "") != parts.end())
        throw SceneError(at + ": write --set KEY=VALUE, KEY a dotted path (camera.fov, object.2.isovalue)");
    if (parts.size() > std::size_t(kMostKeyParts))
        throw SceneError(at + ": a key of more than " + std::to_string(kMostKeyParts) + " dotted parts");
    const std::string text = assignment.substr(eq + 1);
    // The value as TOML (20, [0, 1, 0], true, "text"), or else the text itself as a string.
    toml::table parsed;
    try {
        parsed = toml::parse("v = " + text, at);
    } catch (const toml::parse_error&) {
        parsed = toml::parse("v = " + quoted(text), at);
    }
    // The tables on the way: those that exist, then (once nothing can fail) the missing ones,
    // of which the first is what undoing the assignment removes.
    toml::table* t = &root_;
    std::size_t i = 0;
    for (; i + 1 < parts.size(); ++i) {
        toml::node* n = t->get(parts[i]);
        if (!n) {
            break;
        } else if (toml::table* sub = n->as_table()) {
            t = sub;
        } else if (toml::array* a = n->as_array(); a && i + 2 < parts.size()) {
            // [[object]] and [[light]]: the element by its number (from 1) or its name
            const std::string& pick = parts[++i];
            toml::table* chosen = nullptr;
            for (std::size_t k = 0; k < a->size() && !chosen; ++k) {
                toml::table* e = (*a)[k].as_table();
                if (e && (pick == std::to_string(k + 1) ||
                          (e->get("name") && e->get("name")->value<std::string>() == pick)))
                    chosen = e;
            }
            if (!chosen)
                throw SceneError(at + ": no [[" + parts[i - 1] + "]] '" + pick +
                                 "'; pick one by its number (1 to " + std::to_string(a->size()) +
                                 ") or its name");
            t = chosen;
        } else {
            throw SceneError(at + ": '" + parts[i] + "' is not a table");
        }
    }
    const bool removal = text.find_first_not_of(" \t") == std::string::npos;  // KEY= : its default back
    if (i + 1 < parts.size() && removal) return {t, parts[i], nullptr};  // nothing there to remove
    Written written{t, parts[i], nullptr};
    for (; i + 1 < parts.size(); ++i) t = t->insert_or_assign(parts[i], toml::table{}).first->second.as_table();
    if (written.table == t) written.previous = t->get(parts.back()) ? copyOf(*t->get(parts.back())) : nullptr;
    if (removal) {
        t->erase(parts.back());
        return written;
    }
    toml::node* value = parsed.get("v");
    const toml::key key(parts.back(), value->source());  // an unknown key's error names the --set
    value->visit([&](auto& v) { t->insert_or_assign(key, std::move(v)); });
    return written;
}

SceneDesc SceneDocument::set(const std::vector<std::string>& assignments, int f,
                             const std::function<void(const SceneDesc&)>& accept) {
    // All applied, then the whole checked once (a mode and the keys that go with it change
    // together); on an error each is undone, the last first.
    std::vector<Written> written;
    std::vector<std::unique_ptr<Site>> held;  // the animations of the keys set, set aside
    const bool followed = follow_;
    const std::optional<Orbit> orbited = orbit_;
    auto undo = [&] {
        for (auto w = written.rbegin(); w != written.rend(); ++w) {
            if (w->previous)
                w->previous->visit([&](auto& v) { w->table->insert_or_assign(w->key, std::move(v)); });
            else
                w->table->erase(w->key);
        }
        for (auto& site : held) sites_.push_back(std::move(site));
        follow_ = followed;
        orbit_ = orbited;
    };
    try {
        for (const std::string& a : assignments) {
            written.push_back(override(a));
            const Written& w = written.back();
            for (auto it = sites_.begin(); it != sites_.end();)
                if ((*it)->table == w.table && (*it)->key == w.key)
                    held.push_back(std::move(*it)), it = sites_.erase(it);
                else
                    ++it;
            if (w.table == root_["camera"].as_table() && (w.key == "eye" || w.key == "look_at"))
                follow_ = false, orbit_.reset();
        }
        SceneDesc desc = frame(f);
        if (accept) try {
                accept(desc);
            } catch (const SceneError&) {
                throw;
            } catch (const std::exception& e) {
                throw SceneError(e.what());
            }
        return desc;
    } catch (const SceneError&) {
        undo();
        throw;
    }
}

std::string SceneDocument::text() {
    // Each animated value back as its keys, the [animation] table and `follow` back in place;
    // frame() puts the frame's values in again.
    for (const auto& s : sites_) {
        toml::array keys;
        for (std::size_t k = 0; k < s->frames.size(); ++k) {
            toml::array pair;
            if (s->frames[k] == std::floor(s->frames[k]))
                pair.push_back(static_cast<int64_t>(s->frames[k]));
            else
                pair.push_back(s->frames[k]);
            s->values[k]->visit([&](const auto& v) { pair.push_back(v); });
            keys.push_back(std::move(pair));
        }
        toml::table keyed{{"keys", std::move(keys)}};
        if (s->interpolation != "smooth") keyed.insert("interpolation", s->interpolation);
        place(s->table, s->key, s->array, s->index, std::move(keyed));
    }
    if (animated_) root_.insert_or_assign("animation", toml::table{{"frames", frames_}, {"fps", fps_}});
    toml::table* camera = root_["camera"].as_table();
    if (follow_ && camera) camera->erase("look_at"), camera->insert_or_assign("follow", true);
    if (orbit_ && camera) {
        const Orbit& o = *orbit_;
        camera->erase("eye");
        if (o.lookAtCenter) camera->erase("look_at");
        camera->insert_or_assign("orbit", toml::table{{"center", toml::array{o.center[0], o.center[1], o.center[2]}},
                                                      {"radius", o.radius},
                                                      {"height", o.height},
                                                      {"degrees", o.degrees},
                                                      {"start", o.start}});
    }
    std::ostringstream out;
    out << toml::toml_formatter(root_);
    root_.erase("animation");
    if (follow_ && camera) camera->erase("follow");
    if (orbit_ && camera) camera->erase("orbit");
    return out.str();
}

SceneDesc SceneDocument::frame(int f) {
    const std::string file = file_.string();
    if (f < 0 || f >= frames_)
        throw SceneError(file + ": there is no frame " + std::to_string(f) + " (frames 0 to " +
                         std::to_string(frames_ - 1) + ")");
    const Site* eye = nullptr;
    for (const auto& s : sites_) {
        if (s->track) {
            const std::vector<double> v = s->track->at(f);
            std::size_t i = 0;
            if (s->values.front()->is_array())
                place(s->table, s->key, s->array, s->index,
                      rebuilt(*s->values.front()->as_array(), v, i, s->integers));
            else if (s->integers)
                place(s->table, s->key, s->array, s->index, static_cast<int64_t>(std::llround(v[0])));
            else
                place(s->table, s->key, s->array, s->index, v[0]);
        } else {  // held: the last key at or before f
            std::size_t k = 0;
            while (k + 1 < s->frames.size() && s->frames[k + 1] <= f) ++k;
            s->values[k]->visit([&](const auto& v) { place(s->table, s->key, s->array, s->index, v); });
        }
        if (s->path == "camera.eye") eye = s.get();
    }
    if (orbit_) {
        // Angle 0 in front (-z of the center, where the default eye is), turning counterclockwise
        // seen from above; frame `frames` would be the first again, so a whole turn loops.
        const double turn = (orbit_->start + orbit_->degrees * f / frames_) * M_PI / 180.0;
        const Vec3 eyeAt = orbit_->center + Vec3(orbit_->radius * std::sin(turn), orbit_->height,
                                                 -orbit_->radius * std::cos(turn));
        toml::table* camera = root_["camera"].as_table();
        camera->insert_or_assign("eye", toml::array{eyeAt[0], eyeAt[1], eyeAt[2]});
        if (orbit_->lookAtCenter)
            camera->insert_or_assign("look_at", toml::array{orbit_->center[0], orbit_->center[1], orbit_->center[2]});
    }
    if (follow_) {
        const std::vector<double> p = eye->track->at(f), d = eye->track->derivative(f);
        const double len = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
        if (!(len > 0.0))
            throw SceneError(file + ": the camera's eye stands still at frame " + std::to_string(f) +
                             ", so 'follow' has no direction to look");
        root_["camera"].as_table()->insert_or_assign(
            "look_at", toml::array{p[0] + d[0] / len, p[1] + d[1] / len, p[2] + d[2] / len});
    }
    try {
        return readSceneDesc(root_, file_);
    } catch (const SceneError& e) {
        if (!animated_) throw;
        throw SceneError(std::string(e.what()) + " (frame " + std::to_string(f) + ")");
    }
}

SceneDesc loadSceneDesc(const fs::path& file) { return SceneDocument(file).frame(0); }

}  // namespace volt
