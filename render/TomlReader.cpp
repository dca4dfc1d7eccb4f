#include "render/TomlReader.h"

#include "util/InputChecks.h"
#include "util/Suggest.h"

#include <algorithm>
#include <cmath>

namespace volt {

TomlReader::TomlReader(const toml::table& table, std::string file, std::string context)
    : table_(table), file_(std::move(file)), context_(std::move(context)) {}

std::string TomlReader::where(const std::string& file, const toml::source_region& at) {
    // A value given on the command line (render/SceneDocument.h), or one made for a frame.
    if (at.path && at.path->rfind("--set ", 0) == 0) return *at.path + ": ";
    if (at.begin.line == 0) return file + ": ";
    return file + ":" + std::to_string(at.begin.line) + ":" + std::to_string(at.begin.column) + ": ";
}

void TomlReader::fail(const toml::source_region& at, const std::string& message) const {
    throw SceneError(where(file_, at) + context_ + " " + message);
}

void TomlReader::fail(const toml::node& at, const std::string& message) const { fail(at.source(), message); }

bool TomlReader::has(const char* key) const { return table_.get(key) != nullptr; }

const toml::node* TomlReader::take(const char* key) {
    known_.emplace_back(key);
    used_.insert(key);
    return table_.get(key);
}

const toml::node* TomlReader::node(const char* key) { return take(key); }

std::optional<double> TomlReader::optionalNumber(const char* key) {
    const toml::node* n = take(key);
    if (!n) return std::nullopt;
    if (auto v = n->value<double>(); v && (n->is_integer() || n->is_floating_point())) {
        if (!std::isfinite(*v))
            fail(*n, std::string("'") + key + "' must be a finite number, not " + shortNumber(*v));
        return *v;
    }
    fail(*n, std::string("'") + key + "' must be a number");
}

void TomlReader::failKey(const char* key, const std::string& message) const {
    // A value made for one frame has no place of its own; its table's place is the nearest.
    const toml::node* n = table_.get(key);
    if (n && (n->source().begin.line != 0 || n->source().path)) fail(*n, message);
    failTable(message);
}

void refuseDeepKeys(std::string_view text, const std::string& file) {
    int line = 1, col = 1, dots = 0;
    for (std::size_t i = 0; i < text.size(); ++i, ++col) {
        const char c = text[i];
        if (c == '\n') {
            ++line, col = 0, dots = 0;
        } else if (c == '#') {
            while (i + 1 < text.size() && text[i + 1] != '\n') ++i;
        } else if (c == '"' || c == '\'') {
            // A string to its closing quote (a triple-quoted one to its closing triple).
            const bool triple = text.substr(i, 3) == std::string(3, c);
            const std::string_view end = triple ? text.substr(i, 3) : text.substr(i, 1);
            std::size_t j = i + end.size();
            while (j < text.size() && text.substr(j, end.size()) != end) {
                if (text[j] == '\\' && c == '"') ++j;
                if (j < text.size() && text[j] == '\n') ++line, col = 0;
                ++j, ++col;
            }
            col += int(std::min(j + end.size(), text.size()) - i) - 1;
            i = std::min(j + end.size(), text.size()) - 1;
        } else if (c == '.') {
            if (++dots >= kMostKeyParts)
                throw SceneError(file + ":" + std::to_string(line) + ":" + std::to_string(col) + ": a key of more than " +
                                 std::to_string(kMostKeyParts) + " dotted parts");
        } else if (c == '=' || c == '[' || c == ']' || c == '{' || c == '}' || c == ',') {
            dots = 0;
        }
    }
}

double TomlReader::number(const char* key, double fallback) { return optionalNumber(key).value_or(fallback); }

int TomlReader::integer(const char* key, int fallback) {
    const toml::node* n = take(key);
    if (!n) return fallback;
    if (!n->is_integer()) fail(*n, std::string("'") + key + "' must be an integer");
    const int64_t v = n->as_integer()->get();
    if (v < -(int64_t(1) << 30) || v > (int64_t(1) << 30))
        fail(*n, std::string("'") + key + "' is out of range");
    return static_cast<int>(v);
}

bool TomlReader::boolean(const char* key, bool fallback) {
    const toml::node* n = take(key);
    if (!n) return fallback;
    if (!n->is_boolean()) fail(*n, std::string("'") + key + "' must be true or false");
    return n->as_boolean()->get();
}

std::optional<std::string> TomlReader::optionalString(const char* key) {
    const toml::node* n = take(key);
    if (!n) return std::nullopt;
    if (!n->is_string()) fail(*n, std::string("'") + key + "' must be a string");
    return n->as_string()->get();
}

std::string TomlReader::string(const char* key, const std::string& fallback) {
    return optionalString(key).value_or(fallback);
}

std::string TomlReader::choice(const char* key, const std::string& fallback,
                               const std::vector<std::string>& choices) {
    const std::string v = string(key, fallback);
    if (std::find(choices.begin(), choices.end(), v) != choices.end()) return v;
    std::string list;
    for (const std::string& c : choices) list += (list.empty() ? "'" : ", '") + c + "'";
    fail(*table_.get(key),
         std::string("'") + key + "' must be one of " + list + ", not '" + v + "'" + didYouMean(v, choices));
}

openvdb::Vec3d TomlReader::toVec3(const toml::node& n, const char* key) const {
    const toml::array* a = n.as_array();
    if (!a || a->size() != 3) fail(n, std::string("'") + key + "' must be an array of 3 numbers");
    openvdb::Vec3d v;
    for (size_t i = 0; i < 3; ++i) {
        const toml::node& e = *a->get(i);
        auto x = e.value<double>();
        if (!x || !(e.is_integer() || e.is_floating_point()))
            fail(e, std::string("'") + key + "' must hold numbers");
        if (!std::isfinite(*x))
            fail(e, std::string("'") + key + "' must hold finite numbers, not " + shortNumber(*x));
        v[int(i)] = *x;
    }
    return v;
}

std::optional<openvdb::Vec3d> TomlReader::optionalVec3(const char* key) {
    const toml::node* n = take(key);
    if (!n) return std::nullopt;
    return toVec3(*n, key);
}

openvdb::Vec3d TomlReader::vec3(const char* key, const openvdb::Vec3d& fallback) {
    return optionalVec3(key).value_or(fallback);
}

openvdb::Vec3d TomlReader::vec3OrNumber(const char* key, const openvdb::Vec3d& fallback) {
    const toml::node* n = take(key);
    if (!n) return fallback;
    if (n->is_integer() || n->is_floating_point()) {
        const double x = *n->value<double>();
        if (!std::isfinite(x))
            fail(*n, std::string("'") + key + "' must be a finite number, not " + shortNumber(x));
        return openvdb::Vec3d(x);
    }
    return toVec3(*n, key);
}

openvdb::Vec3d TomlReader::color(const char* key, const openvdb::Vec3d& fallback) {
    const openvdb::Vec3d c = vec3OrNumber(key, fallback);
    if (c[0] < 0.0 || c[1] < 0.0 || c[2] < 0.0) fail(*node(key), std::string("'") + key + "' must not be negative");
    return c;
}

double TomlReader::nonNegative(const char* key, double fallback) {
    const double v = number(key, fallback);
    if (v < 0.0) fail(*node(key), std::string("'") + key + "' must not be negative");
    return v;
}

std::vector<openvdb::Vec3d> TomlReader::vec3List(const char* key) {
    std::vector<openvdb::Vec3d> out;
    const toml::node* n = take(key);
    if (!n) return out;
    const toml::array* a = n->as_array();
    if (!a) fail(*n, std::string("'") + key + "' must be an array of [x, y, z] arrays");
    for (const toml::node& e : *a) out.push_back(toVec3(e, key));
    return out;
}

const toml::table* TomlReader::table(const char* key) {
    const toml::node* n = take(key);
    if (!n) return nullptr;
    if (!n->is_table()) fail(*n, std::string("'") + key + "' must be a table { ... }");
    return n->as_table();
}

std::vector<std::string> TomlReader::unread() const {
    std::vector<std::string> keys;
    for (auto&& [k, v] : table_)
        if (!used_.count(std::string(k.str()))) keys.emplace_back(k.str());
    return keys;
}

void TomlReader::finish() const {
    for (auto&& [k, v] : table_) {
        const std::string key(k.str());
        if (!used_.count(key)) fail(k.source(), "unknown key '" + key + "'" + didYouMean(key, known_));
    }
}

}  // namespace volt
