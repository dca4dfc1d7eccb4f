#pragma once
// The syntax tree of the languages (.csg and .texture; grammar in docs/csg.md). A chain of sums or of
// products is one Binary node, evaluated left to right without recursion: its length is data, its depth is
// not. Nesting (brackets, calls, negations) is limited by the parser to kMaxNesting.

#include <memory>
#include <string>
#include <vector>

namespace volt::lang {

/// How deep brackets, calls and negations may nest before the parser refuses the input.
constexpr int kMaxNesting = 1000;

struct Loc {
    int line = 1;
    int col = 1;
};

struct Expr;
using ExprPtr = std::unique_ptr<Expr>;

struct Arg {
    std::string name;  ///< empty for a positional argument
    ExprPtr value;
    Loc loc;
};

struct Expr {
    enum class Kind { Number, String, Vector, Name, Call, Binary, Negate };
    Kind kind;
    Loc loc;
    double number = 0.0;         ///< Number
    std::string text;            ///< String: its value; Name and Call: the identifier; Binary: its operators
    std::vector<ExprPtr> items;  ///< Vector: its elements; Binary: its operands; Negate: its 1
    std::vector<Loc>
        opLocs;             ///< Binary: where each operator stands (text[i] joins items[i] and items[i + 1])
    std::vector<Arg> args;  ///< Call: its arguments
};

struct Binding {
    std::string name;
    ExprPtr value;
    Loc loc;
};

/// Bindings in order, then the one expression that is the model.
struct Program {
    std::vector<Binding> bindings;
    ExprPtr result;
};

}  // namespace volt::lang
