#pragma once
// The checks every reader applies to what a file, a scene, an expression or a flag says
// (README, "Limits"): numbers must be finite, sizes are estimated before anything is allocated,
// and text from a file is shown only quoted, printable and short.
//
//   if (const std::string why = volt::tooMuchMemory(bytes); !why.empty()) fail("the image " + why);
//   if (!volt::allFinite(v)) fail("...");
//   message += volt::printable(lineFromTheFile);                      // 'abc\x01...' at most 40 characters

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <string_view>

namespace volt {

/// Empty when `bytes` fits volt::defaultMemoryLimit(), else "needs X GiB, more than this machine
/// allows (Y GiB)" (a non-finite estimate never fits).
std::string tooMuchMemory(double bytes);

/// `text` in single quotes, non-printable bytes and quotes as \xNN, cut to `max` characters
/// with "...".
std::string printable(std::string_view text, std::size_t max = 40);
/// The same without the quotes around it (quotes inside kept, newlines as "; "): a library's
/// words inside Volt's line.
std::string plain(std::string_view text, std::size_t max = 200);

/// A message as one line: every control character a space (what `volt` prints of any error).
std::string oneLine(std::string_view message);

/// A number as a user would write it: at most 6 significant digits ("1e+308", not 309 digits).
std::string shortNumber(double value);

/// Each throws std::invalid_argument "WHAT must be positive" (or "... finite"): a size or an
/// angle given to a shape.
void requirePositive(double v, const char* what);
void requireFinite(double v, const char* what);

template <typename V>
bool allFinite(const V& v) {
    for (int i = 0; i < V::size; ++i)
        if (!std::isfinite(double(v[i]))) return false;
    return true;
}

/// Throws std::invalid_argument "WHAT must not have a negative component" for an RGB color
/// (linear, so above 1 is brighter than white, but below 0 is no color), or "... is too large"
/// for a component a float color grid cannot hold.
template <typename V>
void requireColor(const V& c, const char* what) {
    if (!allFinite(c) || !(c[0] >= 0) || !(c[1] >= 0) || !(c[2] >= 0))
        throw std::invalid_argument(std::string(what) + " must not have a negative component");
    for (int i = 0; i < 3; ++i)
        if (double(c[i]) > double(std::numeric_limits<float>::max()))
            throw std::invalid_argument(std::string(what) + " has a component too large for a color");
}

}  // namespace volt
