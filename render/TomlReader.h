#pragma once
// Checked reading of one TOML table of a scene file: each getter marks its key as used, typed
// getters reject values of the wrong type, and finish() rejects every key nobody asked for, so
// a misspelled key is an error naming file, line and column instead of a silent default. Every
// number must be finite (nan and inf are refused where they stand).
//
//   TomlReader cam(table, "scene.toml", "[camera]");
//   double fov = cam.number("fov", 40.0);
//   cam.finish();

#include "render/SceneError.h"

#include <openvdb/Types.h>
#include <toml++/toml.h>

#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

namespace volt {

/// Throws SceneError "file:line:col: ..." for a key of more than 64 dotted parts (a.b.c...):
/// toml++ nests a table a part, recursively, and a long enough key overflows the stack. Checked
/// on the text before it is parsed; strings and comments are skipped.
void refuseDeepKeys(std::string_view text, const std::string& file);
/// The most parts a dotted key may have.
constexpr int kMostKeyParts = 64;

class TomlReader {
public:
    TomlReader(const toml::table& table, std::string file, std::string context);

    bool has(const char* key) const;
    double number(const char* key, double fallback);
    std::optional<double> optionalNumber(const char* key);
    int integer(const char* key, int fallback);
    bool boolean(const char* key, bool fallback);
    std::string string(const char* key, const std::string& fallback);
    std::optional<std::string> optionalString(const char* key);
    /// One of `choices`; the error lists them.
    std::string choice(const char* key, const std::string& fallback, const std::vector<std::string>& choices);
    openvdb::Vec3d vec3(const char* key, const openvdb::Vec3d& fallback);
    std::optional<openvdb::Vec3d> optionalVec3(const char* key);
    /// [x, y, z], or one number for all three (a grey color, a uniform scale).
    openvdb::Vec3d vec3OrNumber(const char* key, const openvdb::Vec3d& fallback);
    /// A color: [r, g, b] or one number for a grey, no component negative.
    openvdb::Vec3d color(const char* key, const openvdb::Vec3d& fallback);
    /// A number that must not be negative (a coefficient, an intensity).
    double nonNegative(const char* key, double fallback);
    /// [[x, y, z], ...]; empty when absent.
    std::vector<openvdb::Vec3d> vec3List(const char* key);
    const toml::table* table(const char* key);
    const toml::node* node(const char* key);

    /// The keys present that no getter has asked for yet, in key order.
    std::vector<std::string> unread() const;
    /// Throws for the first key that no getter asked for.
    void finish() const;

    [[noreturn]] void fail(const toml::node& at, const std::string& message) const;
    [[noreturn]] void fail(const toml::source_region& at, const std::string& message) const;
    [[noreturn]] void failTable(const std::string& message) const { fail(table_.source(), message); }
    /// At the value of `key` when the table has it (so that a value from --set is blamed on the
    /// --set), else at the table: for a check of one key's range.
    [[noreturn]] void failKey(const char* key, const std::string& message) const;
    /// "file:line:col: " for a node.
    static std::string where(const std::string& file, const toml::source_region& at);

    const std::string& file() const { return file_; }

private:
    const toml::node* take(const char* key);
    openvdb::Vec3d toVec3(const toml::node& n, const char* key) const;

    const toml::table& table_;
    std::string file_;
    std::string context_;
    std::set<std::string> used_;
    std::vector<std::string> known_;
};

}  // namespace volt
