// The language's loops, conditions, lists, functions and imports, each against the value it must
// have, and their errors.
#include "csg/CsgVolume.h"
#include "csg/Evaluate.h"
#include "TempDir.h"
#include "lang/Parser.h"
#include "support/IsoVolume.h"
#include "support/LanguageError.h"
#include "voxelize/Primitives.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

namespace volt::csg {
namespace {

Model modelOf(const lang::Source& src) { return evaluate(lang::parse(src), src); }
Model modelOf(const std::string& text) { return modelOf(lang::inlineSource(text)); }

// A number computed by the language, read back as a sphere's radius.
double value(const std::string& prelude, const std::string& expr) {
    const Model m = modelOf(prelude + "\nsphere(radius = 1000 + " + expr + ")");
    return dynamic_cast<const Sphere&>(*m.solid->shape).radius() - 1000.0;
}
double value(const std::string& expr) { return value("", expr); }

std::string errorOf(const lang::Source& src) {
    return test::languageError([&] { modelOf(src); });
}
std::string errorOf(const std::string& text) { return errorOf(lang::Source{"part.csg", text, false}); }

TEST(CsgControlFlow, RangesConditionsAndOperators) {
    EXPECT_EQ(value("max(for i in range(5): i * i)"), 16.0);
    EXPECT_EQ(value("len(range(18))"), 18.0);
    EXPECT_EQ(value("max(range(2, 10, 3))"), 8.0);    // 2, 5, 8
    EXPECT_EQ(value("len(range(0, 1, 0.1))"), 10.0);  // not 11: 1 / 0.1 is a hair above 10
    EXPECT_EQ(value("min(range(10, 0, -2))"), 2.0);   // 10, 8, 6, 4, 2
    EXPECT_EQ(value("len(range(5, 5)) + len(range(5, 0))"), 0.0);
    EXPECT_EQ(value("max(for i in range(10) if i % 3 == 1: i)"), 7.0);
    EXPECT_EQ(value("if 3 > 2 and not (1 == 2) then 5 else 7"), 5.0);
    EXPECT_EQ(value("if 2 >= 3 or 4 <= 3 then 5 else if 1 != 1 then 6 else 7"), 7.0);
    EXPECT_EQ(value("-7 % 3"), 2.0);  // the divisor's sign, as a gear's index wraps
    EXPECT_EQ(value("[4, 5, 6, 7][2] + [10, 20, 30][1]"), 26.0);
    EXPECT_EQ(value("len([[1, 2, 3], [4, 5, 6]] + [[7, 8, 9]])"), 3.0);
    EXPECT_EQ(value("len(for i in range(3): for j in range(4): i * j)"), 3.0);  // a list of lists
    EXPECT_EQ(value("max(for i in range(3): for j in range(4): i * j)"), 6.0);  // spread whole
    // `and` and `or` stop once decided: the division by zero is never evaluated.
    EXPECT_EQ(value("if 0 and 1 / 0 then 1 else 2"), 2.0);
    EXPECT_EQ(value("if 1 or 1 / 0 then 1 else 2"), 1.0);
    EXPECT_EQ(value("x = [1, 2, 3]", "if x == [1, 2, 3] and \"a\" != \"b\" then 1 else 0"), 1.0);
}

TEST(CsgControlFlow, LoopsMakeListsOfShapes) {
    const Model m = modelOf(
        "tooth = translate([10, 0, 0], box([1, 1, 1]))\n"
        "union(for i in range(18): rotate([0, i * 20, 0], tooth))");
    ASSERT_EQ(m.solid->kind, Solid::Kind::Union);
    ASSERT_EQ(m.solid->children.size(), 18u);
    // Each tooth's center at radius 10, 20 degrees on from the one before.
    double previous = 0.0;
    for (std::size_t i = 0; i < 18; ++i) {
        const Solid& rotated = *m.solid->children[i];
        const Vec3d c = rotated.toParent.apply(rotated.children[0]->toParent.apply(Vec3d(0.0)));
        EXPECT_NEAR(std::hypot(c[0], c[2]), 10.0, 1e-12);
        EXPECT_NEAR(c[1], 0.0, 1e-12);
        const double angle = std::atan2(c[2], c[0]) * 180.0 / M_PI;
        if (i > 0) {
            EXPECT_NEAR(std::remainder(angle - previous, 360.0), -20.0, 1e-9) << i;
        }
        previous = angle;
    }
    // A bound list, with more shapes beside it; nested lists are spread whole.
    const Model n = modelOf(
        "row = for i in range(4): translate([i * 3, 0, 0], sphere(1))\n"
        "union(row, sphere(2), for j in range(2): for k in range(3): translate([0, j * 3, k * 3], "
        "sphere(1)))");
    EXPECT_EQ(n.solid->children.size(), 4u + 1u + 6u);
    EXPECT_EQ(modelOf("union(for i in range(1): sphere(1))").solid->kind, Solid::Kind::Shape);  // itself
}

// 10,000 iterations (no recursion, so no stack to run out of): unit cubes that tile a 100 x 100 x 1
// slab, whose volume is theirs.
TEST(CsgControlFlow, TenThousandIterationsBuild) {
    const lang::Source src = lang::inlineSource(
        "voxel_size = 0.5\nunion(for i in range(10000): translate([i % 100, floor(i / 100), 0], box([1, 1, "
        "1])))");
    const Model m = modelOf(src);
    ASSERT_EQ(m.solid->children.size(), 10000u);
    EXPECT_EQ(m.solid->children.back()->toParent.offset, Vec3d(99, 99, 0));
    EXPECT_NEAR(test::isoVolume(*buildVolume(src).density) / 10000.0, 1.0, 0.002);
}

// A recursion 1,000 calls deep builds a model 1,000 unions deep, which samples: balls of radius 3
// stacked 0.1 apart, a capsule.
TEST(CsgControlFlow, DeepRecursionBuildsADeepModel) {
    const lang::Source src = lang::inlineSource(
        "voxel_size = 0.25\n"
        "def stack(n) = if n == 0 then sphere(3) else union(translate([0, 0.1, 0], stack(n - 1)), "
        "sphere(3))\n"
        "stack(999)");
    const double capsule = M_PI * 9 * 99.9 + 4.0 / 3.0 * M_PI * 27;
    EXPECT_NEAR(test::isoVolume(*buildVolume(src).density) / capsule, 1.0, 0.005);
}

TEST(CsgControlFlow, FunctionsWithNamedAndDefaultArguments) {
    const std::string defs =
        "def hyp(a, b = 4) = sqrt(a * a + b * b)\n"
        "def fact(n) = if n <= 1 then 1 else n * fact(n - 1)\n"
        "def depth(n) = if n == 0 then 0 else 1 + depth(n - 1)\n"
        "def twice(x, y = x * 2) = y\n"
        "def area(r) = { pi = 3.14159; pi * r * r }\n";
    EXPECT_DOUBLE_EQ(value(defs, "hyp(3)"), 5.0);
    EXPECT_DOUBLE_EQ(value(defs, "hyp(b = 12, a = 5)"), 13.0);
    EXPECT_DOUBLE_EQ(value(defs, "fact(10)"), 3628800.0);
    EXPECT_DOUBLE_EQ(value(defs, "depth(999)"), 999.0);  // 1,000 calls deep: the limit
    EXPECT_DOUBLE_EQ(value(defs, "twice(3) + twice(3, 1)"), 7.0);
    EXPECT_NEAR(value(defs, "area(2) + hyp(3) + fact(3) + depth(1) + twice(1)"), 3.14159 * 4 + 5 + 6 + 1 + 2,
                1e-9);
    // A function of shapes: a bolt of two sizes, its parts where the arguments put them.
    const Model m = modelOf(
        "def bolt(d, length = 20) = union(cylinder(d / 2, length), translate([0, length / 2, 0], "
        "hex_prism(d, d / 2)))\n"
        "union(bolt(10), translate([30, 0, 0], bolt(6, length = 40)))");
    ASSERT_EQ(m.solid->children.size(), 2u);
    const Solid& small = *m.solid->children[1]->children[0];
    EXPECT_EQ(small.kind, Solid::Kind::Union);
    EXPECT_NEAR(small.children[1]->toParent.offset[1], 20.0, 1e-12);
}

TEST(CsgControlFlow, ErrorsNameThePlace) {
    EXPECT_EQ(errorOf("def f(n) = if n == 0 then 0 else 1 + f(n - 1)\nsphere(1 + f(1000))"),
              "part.csg:1:38: f(): calls nested deeper than 1000 (a recursion that does not end?)");
    EXPECT_EQ(errorOf("def f(n) = f(n)\nsphere(f(1))"),
              "part.csg:1:12: f(): calls nested deeper than 1000 (a recursion that does not end?)");
    // A model nested deeper than the sampler walks: 999 calls of 11 transforms each.
    std::string deep = "f(n - 1)";
    for (int i = 0; i < 11; ++i) deep = "translate([0, 0, 0], " + deep + ")";
    EXPECT_EQ(errorOf("def f(n) = if n == 0 then sphere(1) else " + deep + "\nf(999)"),
              "part.csg:1:126: translate(): the model nests deeper than 4000 operations and transforms");
    EXPECT_EQ(errorOf("def hyp(a, b = 4) = a + b\nsphere(hyp(3, width = 1))"),
              "part.csg:2:15: hyp() has no argument 'width'");
    EXPECT_EQ(errorOf("def hyp(length, b = 4) = length + b\nsphere(hyp(lenght = 3))"),
              "part.csg:2:12: hyp() has no argument 'lenght' (did you mean 'length'?)");
    EXPECT_EQ(errorOf("def hyp(a, b = 4) = a + b\nsphere(hyp(b = 1))"),
              "part.csg:2:8: hyp(): missing argument 'a'");
    EXPECT_EQ(errorOf("def sphere(r) = r\nsphere(1)"),
              "part.csg:1:1: 'sphere' is a function and cannot be rebound");
    EXPECT_EQ(errorOf("r = 2\nsphere(r(1))"), "part.csg:2:8: 'r' is a value, not a function");
    EXPECT_EQ(errorOf("sphere(if box([1, 1, 1]) then 1 else 2)"),
              "part.csg:1:11: 'if' takes a number (a comparison's 1 or 0), not a shape");
    EXPECT_EQ(errorOf("sphere(1 < 2 < 3)"),
              "part.csg:1:14: comparisons do not chain: write 'a < b and b < c'");
    EXPECT_EQ(errorOf("sphere([1, 2, 3][3])"),
              "part.csg:1:18: index 3 is not one of the 3 items (0 to 3 - 1)");
    EXPECT_EQ(errorOf("union(for i in range(0): sphere(1))"), "part.csg:1:7: union(): the list is empty");
    EXPECT_EQ(errorOf("sphere(len(range(1e9)))"),
              "part.csg:1:12: range(): that is 1000000000 items, more than the 1000000 a range may have");
    // Work that grows without end stops at the step limit, not in a hang or out of memory.
    const std::string tooMuch =
        "the model takes more than 10,000,000 steps to evaluate (a loop or a recursion too large?)";
    EXPECT_NE(errorOf("def f(n) = if n == 0 then 1 else f(n - 1) + f(n - 1)\nsphere(f(40))").find(tooMuch),
              std::string::npos);
    EXPECT_NE(
        errorOf("a = range(1000)\nb = a + a\nc = b + b\nd = c + c\ne = d + d\nf = e + e\ng = f + f\n"
                "h = g + g\ni = h + h\nj = i + i\nk = j + j\nl = k + k\nm = l + l\nn = m + m\nsphere(len(n))")
            .find(tooMuch),
        std::string::npos);
    EXPECT_NE(errorOf("sphere(len(for i in range(100000): range(100000)))").find(tooMuch), std::string::npos);
    EXPECT_EQ(errorOf("union(for i in 5: sphere(1))"),
              "part.csg:1:16: 'for' takes a list or a vector, not a number");
    EXPECT_EQ(errorOf("translate([1, 2], sphere(1))"),
              "part.csg:1:11: translate(): 'offset' takes a vector [x, y, z], not a list of 2 items");
    EXPECT_EQ(errorOf("x = { voxel_size = 2; 3 }\nsphere(x)"),
              "part.csg:1:7: 'voxel_size' is a setting: set it at the top of the file");
    EXPECT_EQ(errorOf("def f(a, a) = 1\nsphere(1)"), "part.csg:1:10: parameter 'a' is named twice");
    EXPECT_EQ(errorOf("def f(a = 1, b) = 1\nsphere(1)"),
              "part.csg:1:14: parameter 'b' needs a default: it follows one that has one");
    EXPECT_EQ(errorOf("sphere(! 1)"),
              "part.csg:1:8: '!' is not an operator: write 'not' (or '!=' to compare)");
}

TEST(CsgControlFlow, UnusedFunctionsAndBlockBindingsAreWarnings) {
    const lang::Source src{"part.csg",
                           "def unused(x) = x\ndef used(x) = { tooth = box([1, 1, 1]); sphere(x) }\n"
                           "union(used(1), used(2))\n",
                           false};
    EXPECT_EQ(
        modelOf(src).warnings,
        (std::vector<std::string>{
            "part.csg:2:17: warning: 'tooth' is bound but never used: a shape that is not part of the result",
            "part.csg:1:1: warning: function 'unused' is defined but never called"}));
}

class CsgImport : public ::testing::Test {
protected:
    void SetUp() override { std::filesystem::create_directories(dir_ / "parts"); }
    std::string write(const std::string& name, const std::string& text) {
        return dir_.write(name, text).string();
    }
    test::TempDir dir_;
};

TEST_F(CsgImport, BringsBindingsAndFunctionsRelativeToTheImporter) {
    write("parts/sizes.csg", "ring_width = 6\n");
    // A library imported through another, and directly: one set of names, no conflict.
    write(
        "parts/ring.csg",
        "import(\"sizes.csg\")\nvoxel_size = 9\ndef ring(r, w = ring_width) = torus(r, w / 2)\nring(100)\n");
    const std::string main =
        write("main.csg", "import(\"parts/ring.csg\")\nimport(\"parts/sizes.csg\")\nring(10 + ring_width)\n");
    const Model m = modelOf(lang::loadSource(main));
    EXPECT_FALSE(m.voxelSize.has_value());  // an imported file's settings are its own
    const Volume v = buildVolume(lang::loadSource(main), {.voxelSize = 0.25});
    EXPECT_TRUE(m.warnings.empty());
    // The torus R = 16, r = 3: its volume 2 pi^2 R r^2.
    EXPECT_NEAR(test::isoVolume(*v.density) / (2 * M_PI * M_PI * 16 * 9), 1.0, 0.002);
}

TEST_F(CsgImport, CyclesAndConflictsAreRefused) {
    write("a.csg", "import(\"parts/b.csg\")\nsphere(1)\n");
    write("parts/b.csg", "x = 1\nimport(\"c.csg\")\n");
    const std::string c = write("parts/c.csg", "import(\"../a.csg\")\n");
    EXPECT_EQ(errorOf(lang::loadSource((dir_ / "a.csg").string())),
              c + ":1:1: import cycle: a.csg -> b.csg -> c.csg -> a.csg");
    write("self.csg", "import(\"self.csg\")\nsphere(1)\n");
    EXPECT_EQ(errorOf(lang::loadSource((dir_ / "self.csg").string())),
              (dir_ / "self.csg").string() + ":1:1: import cycle: self.csg -> self.csg");
    write("lib.csg", "r = 1\n");
    const std::string clash = write("clash.csg", "r = 2\nimport(\"lib.csg\")\nsphere(r)\n");
    EXPECT_EQ(errorOf(lang::loadSource(clash)),
              clash + ":2:1: 'r' is already bound at line 1; a name is bound once");
    const std::string missing = write("missing.csg", "import(\"nowhere.csg\")\nsphere(1)\n");
    EXPECT_EQ(errorOf(lang::loadSource(missing)),
              missing + ":1:1: import(): " + (dir_ / "nowhere.csg").string() + ": no such file");
}

}  // namespace
}  // namespace volt::csg
