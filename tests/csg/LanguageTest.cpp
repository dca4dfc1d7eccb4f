#include "csg/CsgVolume.h"
#include "csg/Evaluate.h"
#include "lang/Parser.h"
#include "support/LanguageError.h"
#include "volume/VolumeFile.h"
#include "voxelize/Primitives.h"

#include <gtest/gtest.h>

#include <cmath>

namespace volt::csg {
namespace {

std::string errorOf(const lang::Source& src) {
    return test::languageError([&] { evaluate(lang::parse(src), src); });
}
std::string errorOf(const std::string& expr) { return errorOf(lang::inlineSource(expr)); }

TEST(CsgLanguage, SphereByNameOrPosition) {
    for (const char* text : {"sphere(radius=20)", "sphere(20)", "  sphere( radius = 2e1 , ) # a comment"}) {
        const lang::Source src = lang::inlineSource(text);
        const Model m = evaluate(lang::parse(src), src);
        const auto* sphere = dynamic_cast<const Sphere*>(m.solid->shape.get());
        ASSERT_NE(sphere, nullptr) << text;
        EXPECT_DOUBLE_EQ(sphere->radius(), 20.0);
    }
}

// What looks like a mistake is a warning a line, at the binding: a misspelled setting or
// argument with its did-you-mean, a shape left out of the model; what is used is not.
TEST(CsgLanguage, UnusedBindingsAreWarnings) {
    const lang::Source src{"part.csg",
                           "voxel_sise = 0.2\nr = 4\ntooth = box([1, 2, 3])\nradious = 4\nlarge = 100\n"
                           "hole = sphere(r)\ndifference(box([10, 10, 10]), hole)\n",
                           false};
    const Model m = evaluate(lang::parse(src), src);
    EXPECT_EQ(
        m.warnings,
        (std::vector<std::string>{
            "part.csg:1:1: warning: 'voxel_sise' is bound but never used (did you mean the setting "
            "'voxel_size'?)",
            "part.csg:3:1: warning: 'tooth' is bound but never used: a shape that is not part of the result",
            "part.csg:4:1: warning: 'radious' is bound but never used (did you mean the argument 'radius'?)",
            "part.csg:5:1: warning: 'large' is bound but never used"}));
    const lang::Source clean = lang::inlineSource("voxel_size = 0.5\nr = 2\nsphere(r)");
    EXPECT_TRUE(evaluate(lang::parse(clean), clean).warnings.empty());
}

// The math functions against their closed forms, angles in degrees; a result that is not finite
// is an error at the call.
TEST(CsgLanguage, MathFunctions) {
    auto value = [](const std::string& expr) {
        const lang::Source src = lang::inlineSource("sphere(radius = 100 + " + expr + ")");
        return dynamic_cast<const Sphere&>(*evaluate(lang::parse(src), src).solid->shape).radius() - 100.0;
    };
    EXPECT_NEAR(value("sin(30)"), 0.5, 1e-12);
    EXPECT_NEAR(value("cos(60)"), 0.5, 1e-12);
    EXPECT_NEAR(value("tan(45)"), 1.0, 1e-12);
    EXPECT_NEAR(value("asin(0.5)"), 30.0, 1e-9);
    EXPECT_NEAR(value("acos(0.5)"), 60.0, 1e-9);
    EXPECT_NEAR(value("atan(1)"), 45.0, 1e-9);
    EXPECT_NEAR(value("atan2(1, -1)"), 135.0, 1e-9);
    EXPECT_DOUBLE_EQ(value("sqrt(2) * sqrt(2)"), 2.0);
    EXPECT_DOUBLE_EQ(value("abs(-3) + floor(2.7) + ceil(2.2) + round(2.5)"), 3.0 + 2.0 + 3.0 + 3.0);
    EXPECT_NEAR(value("exp(1)"), std::exp(1.0), 1e-12);
    EXPECT_NEAR(value("log(exp(2))"), 2.0, 1e-12);
    EXPECT_DOUBLE_EQ(value("pow(2, 10)"), 1024.0);
    EXPECT_DOUBLE_EQ(value("min(4, 2, 9, 3)"), 2.0);
    EXPECT_DOUBLE_EQ(value("max(4, 2, 9, 3)"), 9.0);
    EXPECT_EQ(errorOf("sphere(sqrt(-1))"), "<expr>:8: sqrt(): the result is not a finite number");
    EXPECT_EQ(errorOf("sphere(pow(10, 400))"), "<expr>:8: pow(): the result is not a finite number");
    EXPECT_EQ(errorOf("sphere(log(0))"), "<expr>:8: log(): the result is not a finite number");
    EXPECT_EQ(errorOf("sphere(min(1))"), "<expr>:8: min(): missing argument 'b'");
}

TEST(CsgLanguage, BindingsAndSettings) {
    const lang::Source src{
        "model.csg",
        "# a ball\nvoxel_size = 0.25\nfilter = \"box\"\nr = 3\nball = sphere(\n  radius = r)\nball\n", false};
    const Model m = evaluate(lang::parse(src), src);
    EXPECT_DOUBLE_EQ(*m.voxelSize, 0.25);
    EXPECT_EQ(*m.filter, "box");
    EXPECT_DOUBLE_EQ(dynamic_cast<const Sphere&>(*m.solid->shape).radius(), 3.0);
}

TEST(CsgLanguage, ErrorsPointAtTheirColumn) {
    EXPECT_EQ(errorOf("sphere(radius=)"), "<expr>:15: expected an expression, found ')'");
    EXPECT_EQ(errorOf("sphear(20)"), "<expr>:1: unknown function 'sphear' (did you mean 'sphere'?)");
    EXPECT_EQ(errorOf("sphere(radus=2)"),
              "<expr>:8: sphere() has no argument 'radus' (did you mean 'radius'?)");
    EXPECT_EQ(errorOf("sphere(radius=\"big\")"),
              "<expr>:15: sphere(): 'radius' takes a number, not a string");
    EXPECT_EQ(errorOf("sphere()"), "<expr>:1: sphere(): missing argument 'radius'");
    EXPECT_EQ(errorOf("sphere(1, 2)"), "<expr>:11: sphere() takes 1 argument(s), given more");
    EXPECT_EQ(errorOf("sphere(-3)"), "<expr>:1: sphere(): radius must be positive");
    // An argument out of its domain is refused, not replaced by a default.
    EXPECT_EQ(errorOf("thread(5, 1, 10, depth = -0.2)"), "<expr>:1: thread(): depth must be positive");
    EXPECT_EQ(errorOf("thread(5, 1, 10, 0)"), "<expr>:1: thread(): depth must be positive");
    EXPECT_EQ(errorOf("color([0.5, -1, 0], sphere(1))"), "<expr>:1: color(): rgb must not have a negative component");
    EXPECT_EQ(errorOf("sphere(20"), "<expr>:7: this '(' is not closed: expected ')' before the end of the input");
    EXPECT_EQ(errorOf("sphere(2) sphere(3)"), "<expr>:11: expected a new line or ';', found 'sphere'");
    EXPECT_EQ(errorOf("[1, 2, 3]"), "<expr>:1: the model must be a shape, not a vector [x, y, z]");
    EXPECT_EQ(errorOf("sphere(radius=$)"), "<expr>:15: unexpected character '$'");
}

TEST(CsgLanguage, FileErrorsNameLineAndColumn) {
    const lang::Source src{"parts/ball.csg", "r = 2\n\nsphere(radius = rr)\n", false};
    EXPECT_EQ(errorOf(src), "parts/ball.csg:3:17: unknown name 'rr' (did you mean 'r'?)");
    const lang::Source bad{"s.csg", "voxel_size = \"fine\"\nsphere(1)\n", false};
    EXPECT_EQ(errorOf(bad), "s.csg:1:14: setting 'voxel_size' takes a number, not a string");
    // A bracket left open is reported where it was opened, though noticed lines later.
    const lang::Source open{"u.csg", "union(sphere(3),\n   box([1, 2, 3])\nsphere(2)\n", false};
    EXPECT_EQ(errorOf(open), "u.csg:1:6: this '(' is not closed: expected ')' before 'sphere' at line 3, column 1");
    const lang::Source list{"l.csg", "p = [1, 2\nsphere(p[0])\n", false};
    EXPECT_EQ(errorOf(list), "l.csg:1:5: this '[' is not closed: expected ']' before 'sphere' at line 2, column 1");
}

// A function's body, or a binding's value, may start on the line after its '='.
TEST(CsgLanguage, AValueMayStartOnTheLineAfterItsEquals) {
    auto radius = [](const std::string& text) {
        const lang::Source src{"f.csg", text, false};
        return dynamic_cast<const Sphere&>(*evaluate(lang::parse(src), src).solid->shape).radius();
    };
    EXPECT_DOUBLE_EQ(radius("def ball(r) =\n    sphere(2 * r)\nball(3)\n"), 6.0);
    EXPECT_DOUBLE_EQ(radius("r =\n  4\nsphere(r)\n"), 4.0);
    EXPECT_EQ(errorOf(lang::Source{"e.csg", "def ball(r) =\n\n", false}),
              "e.csg:3:1: expected an expression, found the end of the input");
}

TEST(CsgLanguage, Arithmetic) {
    auto radius = [](const std::string& expr) {
        const lang::Source src = lang::inlineSource("sphere(" + expr + ")");
        return dynamic_cast<const Sphere&>(*evaluate(lang::parse(src), src).solid->shape).radius();
    };
    EXPECT_DOUBLE_EQ(radius("1 + 2 * 3"), 7.0);
    EXPECT_DOUBLE_EQ(radius("(1 + 2) * 3"), 9.0);
    EXPECT_DOUBLE_EQ(radius("10 - 4 - 3"), 3.0);
    EXPECT_DOUBLE_EQ(radius("-2 * -3 / 4"), 1.5);
    const lang::Source src = lang::inlineSource("v = [1, 2, 3]\ntranslate(2 * v - [0, 4, 0] / 2, sphere(1))");
    EXPECT_EQ(evaluate(lang::parse(src), src).solid->toParent.offset, openvdb::Vec3d(2, 2, 6));
    EXPECT_EQ(errorOf("sphere(1 + \"a\")"), "<expr>:10: '+' cannot combine a number and a string");
    EXPECT_EQ(errorOf("sphere([1, 2, 3] * [1, 2, 3])"),
              "<expr>:18: '*' cannot combine a vector [x, y, z] and a vector [x, y, z]");
    EXPECT_EQ(errorOf("sphere(1 / (2 - 2))"), "<expr>:10: division by zero");
    EXPECT_EQ(errorOf("-sphere(1)"), "<expr>:1: '-' cannot negate a shape");
}

TEST(CsgLanguage, OperationsTakeAnyNumberOfShapes) {
    const lang::Source src =
        lang::inlineSource("difference(box([4, 4, 4]), sphere(1), translate([2, 0, 0], sphere(1)))");
    const Model m = evaluate(lang::parse(src), src);
    EXPECT_EQ(m.solid->kind, Solid::Kind::Difference);
    ASSERT_EQ(m.solid->children.size(), 3u);
    EXPECT_EQ(m.solid->children[2]->kind, Solid::Kind::Transform);
    EXPECT_EQ(errorOf("union(sphere(1), sphere(2), 3)"),
              "<expr>:29: union(): argument 3 takes a shape or a profile, not a number");
}

TEST(CsgVolume, OverridesWinOverTheFile) {
    initializeOpenVDB();
    const lang::Source src{"s.csg", "voxel_size = 0.5\nsphere(4)\n", false};
    EXPECT_DOUBLE_EQ(buildVolume(src).transform().voxelSize()[0], 0.5);
    Overrides o;
    o.voxelSize = 0.25;
    o.filter = "tent";
    const Volume v = buildVolume(src, o);
    EXPECT_DOUBLE_EQ(v.transform().voxelSize()[0], 0.25);
    EXPECT_EQ(v.filter, "tent");
}

}  // namespace
}  // namespace volt::csg
