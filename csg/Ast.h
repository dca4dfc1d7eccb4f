#pragma once
// The syntax tree of the .csg language (grammar in docs/csg.md).

#include <memory>
#include <string>
#include <vector>

namespace volt::csg {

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
    std::string text;            ///< String: its value; Name and Call: the identifier; Binary: + - * /
    std::vector<ExprPtr> items;  ///< Vector: its elements; Binary: its 2 operands; Negate: its 1
    std::vector<Arg> args;       ///< Call: its arguments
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

}  // namespace volt::csg
