#pragma once
// The syntax tree of the languages (.csg and .texture; grammar in docs/csg.md). A chain of sums or of
// products is one Binary node, evaluated left to right without recursion: its length is data, its depth is
// not. Nesting (brackets, calls, negations, ifs, loops, blocks) is limited by the parser to kMaxNesting,
// and a user function's recursion by the evaluator to the same number of calls.

#include <memory>
#include <string>
#include <vector>

namespace volt::lang {

/// How deep expressions may nest before the parser refuses the input, and how deep user functions
/// may recurse before the evaluator does.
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

/// A parameter of a user function: `d` or `length = 20`.
struct ParamDecl {
    std::string name;
    ExprPtr defaultValue;  ///< null: required
    Loc loc;
};

/// `name = value`, `def name(params) = value`, or `import("file.csg")` (name: the path).
struct Statement {
    enum class Kind { Bind, Def, Import };
    Kind kind = Kind::Bind;
    std::string name;
    ExprPtr value;  ///< Bind: the value; Def: the body
    std::vector<ParamDecl> params;
    Loc loc;
};

/// Statements in order, then the one expression that is their value (absent in a file that is only
/// imported).
struct Block {
    std::vector<Statement> statements;
    ExprPtr result;
    Loc end;  ///< where the text ends, for "no model expression"
};

struct Expr {
    /// Binary operators (`text`): + - * / %, comparisons < l(<=) > g(>=) e(==) n(!=), and & (and), | (or).
    enum class Kind { Number, String, List, Name, Call, Binary, Negate, Not, If, For, Index, Block };
    Kind kind;
    Loc loc;
    double number = 0.0;  ///< Number
    std::string text;     ///< String: its value; Name, Call, For: the identifier; Binary: its operators
    /// List: its elements; Binary: its operands; Negate, Not: its 1; If: condition, then, else;
    /// For: the sequence, the body and, when there is one, the filter; Index: the sequence and index.
    std::vector<ExprPtr> items;
    std::vector<Loc>
        opLocs;             ///< Binary: where each operator stands (text[i] joins items[i] and items[i + 1])
    std::vector<Arg> args;  ///< Call: its arguments
    std::unique_ptr<Block> block;  ///< Block: `{ statements; result }`
};

/// A whole file: its top-level block.
using Program = Block;

/// How an operator of Expr::text is written ("<=" for 'l').
std::string operatorText(char op);

}  // namespace volt::lang
