#include "texture/TextureFunctions.h"
#include "lang/MathFunctions.h"

#include "lang/Parser.h"
#include "texture/ImageTexture.h"
#include "texture/Procedural.h"
#include "util/InputChecks.h"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace volt {

using lang::Args;
using lang::optional;
using lang::required;
using lang::Type;
using lang::Value;
using lang::VectorList;
using openvdb::Vec3d;

namespace {

double positive(const Args& a, std::size_t i, const char* what) {
    if (!(a.number(i) > 0.0)) throw std::invalid_argument(std::string(what) + " must be positive");
    return a.number(i);
}

Vec3d direction(const Args& a, std::size_t i, const char* what) {
    if (a.vector(i).length() == 0.0)
        throw std::invalid_argument(std::string(what) + " must not be [0, 0, 0]");
    return a.vector(i);
}

ColorRamp ramp(const Args& a, std::size_t i) {
    if (a.list(i).empty()) throw std::invalid_argument("colors must hold at least one color");
    for (const Vec3d& c : a.list(i)) requireColor(c, "each of colors");
    return ColorRamp{a.list(i)};
}

double nonNegative(const Args& a, std::size_t i, const char* what) {
    if (!(a.number(i) >= 0.0)) throw std::invalid_argument(std::string(what) + " must not be negative");
    return a.number(i);
}

std::uint64_t seed(const Args& a, std::size_t i) {
    const double s = a.number(i);
    if (!(s >= 0.0) || s != std::floor(s) || s > 9.0e15)
        throw std::invalid_argument("seed must be a whole number >= 0");
    return static_cast<std::uint64_t>(s);
}

int octaves(const Args& a, std::size_t i) {
    const double n = a.number(i);
    if (!(n >= 1.0 && n <= 16.0) || n != std::floor(n))
        throw std::invalid_argument("octaves must be a whole number from 1 to 16");
    return static_cast<int>(n);
}

// A texture argument, or a color standing for a constant texture, or a number for a gray
// (within [lo, hi]: a mix's weight).
SolidTexturePtr textureArg(const Args& a, std::size_t i, const char* what, double hi) {
    const Type* type = lang::typeOf(a.values[i]);
    if (type == &kTexture) return a.object(kTexture, i);
    if (type == &lang::type::Vector) return requireColor(a.vector(i), what), constantTexture(a.vector(i));
    if (!(a.number(i) >= 0.0 && a.number(i) <= hi))
        throw std::invalid_argument(std::string(what) + " " + shortNumber(a.number(i)) + " is not in [0, " +
                                    shortNumber(hi) + "]");
    return constantTexture(Vec3d(a.number(i)));
}

lang::Param textureParam(const char* name, const Type& alternative) {
    return {name, &kTexture, std::nullopt, &alternative};
}

const VectorList kWhiteBlack{{1, 1, 1}, {0, 0, 0}};
const VectorList kMarble{{0.92, 0.91, 0.88}, {0.78, 0.77, 0.75}, {0.35, 0.34, 0.36}};
const VectorList kWood{{0.62, 0.41, 0.22}, {0.50, 0.31, 0.15}, {0.33, 0.19, 0.08}};
const VectorList kGranite{{0.82, 0.78, 0.76}, {0.55, 0.48, 0.47}, {0.12, 0.11, 0.12}};

Value texture(SolidTexturePtr t) { return kTexture.wrap(std::move(t)); }

Value moved(const Affine& m, const Args& a) { return texture(transformedTexture(m, a.object(kTexture, 1))); }

}  // namespace

const lang::FunctionTable& textureFunctions() {
    namespace T = lang::type;
    static const lang::FunctionTable table = lang::withMath({
        {"checker",
         {{optional("size", 1.0), optional("colors", lang::makeList(kWhiteBlack))},
          false,
          [](const Args& a) { return texture(checkerTexture(positive(a, 0, "size"), ramp(a, 1))); }}},
        {"bands",
         {{optional("width", 1.0), optional("direction", Vec3d(0, 0, 1)),
           optional("colors", lang::makeList(kWhiteBlack))},
          false,
          [](const Args& a) {
              return texture(bandsTexture(positive(a, 0, "width"), direction(a, 1, "direction"), ramp(a, 2)));
          }}},
        {"noise",
         {{optional("scale", 1.0), optional("colors", lang::makeList(kWhiteBlack)), optional("seed", 0.0)},
          false,
          [](const Args& a) {
              return texture(noiseTexture(positive(a, 0, "scale"), seed(a, 2), ramp(a, 1)));
          }}},
        {"turbulence",
         {{optional("scale", 1.0), optional("octaves", 6.0), optional("colors", lang::makeList(kWhiteBlack)),
           optional("seed", 0.0)},
          false,
          [](const Args& a) {
              return texture(
                  turbulenceTexture(positive(a, 0, "scale"), octaves(a, 1), seed(a, 3), ramp(a, 2)));
          }}},
        {"marble",
         {{optional("scale", 1.0), optional("colors", lang::makeList(kMarble)), optional("turbulence", 1.5),
           optional("direction", Vec3d(1, 0, 0)), optional("octaves", 6.0), optional("seed", 0.0)},
          false,
          [](const Args& a) {
              return texture(marbleTexture(positive(a, 0, "scale"), direction(a, 3, "direction"),
                                           nonNegative(a, 2, "turbulence"),
                                           octaves(a, 4), seed(a, 5), ramp(a, 1)));
          }}},
        {"wood",
         {{optional("scale", 1.0), optional("colors", lang::makeList(kWood)), optional("turbulence", 0.3),
           optional("axis", Vec3d(0, 0, 1)), optional("center", Vec3d(0, 0, 0)), optional("seed", 0.0)},
          false,
          [](const Args& a) {
              return texture(woodTexture(positive(a, 0, "scale"), direction(a, 3, "axis"), a.vector(4),
                                         nonNegative(a, 2, "turbulence"), seed(a, 5), ramp(a, 1)));
          }}},
        {"granite",
         {{optional("scale", 1.0), optional("colors", lang::makeList(kGranite)), optional("seed", 0.0)},
          false,
          [](const Args& a) {
              return texture(graniteTexture(positive(a, 0, "scale"), seed(a, 2), ramp(a, 1)));
          }}},
        {"value",
         {{optional("colors", lang::makeList(kWhiteBlack)), optional("low", 0.0), optional("high", 1.0)},
          false,
          [](const Args& a) {
              if (a.number(1) == a.number(2)) throw std::invalid_argument("low and high must differ");
              return texture(valueTexture(a.number(1), a.number(2), ramp(a, 0)));
          }}},
        {"color",
         {{required("rgb", T::Vector)},
          false,
          [](const Args& a) { return requireColor(a.vector(0), "rgb"), texture(constantTexture(a.vector(0))); }}},
        {"mix",
         {{textureParam("a", T::Vector), textureParam("b", T::Vector), textureParam("by", T::Number)},
          false,
          [](const Args& a) {
              constexpr double kAny = std::numeric_limits<double>::infinity();
              return texture(
                  mixTexture(textureArg(a, 0, "a", kAny), textureArg(a, 1, "b", kAny), textureArg(a, 2, "by", 1.0)));
          }}},
        {"image",
         {{required("path", T::String), optional("projection", std::string("planar")),
           optional("axis", Vec3d(0, 0, 1)), optional("origin", Vec3d(0, 0, 0)), optional("width", 1.0),
           optional("height", 1.0)},
          false,
          [](const Args& a) {
              ImageProjection p;
              p.kind = projection2DFromString(a.string(1));
              p.axis = direction(a, 2, "axis");
              p.origin = a.vector(3);
              p.width = positive(a, 4, "width");
              p.height = positive(a, 5, "height");
              try {
                  return texture(imageTexture(a.baseDir / a.string(0), p));
              } catch (const std::runtime_error& e) {
                  throw std::invalid_argument(e.what());
              }
          }}},
        {"translate",
         {{required("offset", T::Vector), required("texture", kTexture)},
          false,
          [](const Args& a) { return moved(Affine::translation(a.vector(0)), a); }}},
        {"rotate",
         {{required("degrees", T::Vector), required("texture", kTexture)},
          false,
          [](const Args& a) { return moved(Affine::rotation(a.vector(0)), a); }}},
        {"scale",
         {{{"factor", &T::Number, std::nullopt, &T::Vector}, required("texture", kTexture)},
          false,
          [](const Args& a) { return moved(Affine::scaling(lang::scaleFactors(a.values[0])), a); }}},
    });
    return table;
}

SolidTexturePtr parseTexture(const lang::Source& source) {
    const lang::Program program = lang::parse(source);
    std::map<std::string, Value> settings;
    return kTexture.unwrap(
        lang::evaluateResult(program, source, textureFunctions(), {}, settings, kTexture, "the texture"));
}

}  // namespace volt
