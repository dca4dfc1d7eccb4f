#include "lang/Parser.h"

#include "util/InputChecks.h"
#include "util/LargeStack.h"

#include <cctype>
#include <algorithm>
#include <charconv>
#include <initializer_list>

namespace volt::lang {

namespace {

enum class Tok {
    Number,
    String,
    Ident,
    LParen,
    RParen,
    LBracket,
    RBracket,
    Comma,
    Equals,
    Minus,
    Plus,
    Star,
    Slash,
    Percent,
    LBrace,
    RBrace,
    Colon,
    Compare,  ///< < <= > >= == != (text: the operator's code, as Expr::text holds it)
    End,
    Eos
};

const char* describe(Tok t) {
    switch (t) {
    case Tok::Number: return "a number";
    case Tok::String: return "a string";
    case Tok::Ident: return "a name";
    case Tok::LParen: return "'('";
    case Tok::RParen: return "')'";
    case Tok::LBracket: return "'['";
    case Tok::RBracket: return "']'";
    case Tok::Comma: return "','";
    case Tok::Equals: return "'='";
    case Tok::Minus: return "'-'";
    case Tok::Plus: return "'+'";
    case Tok::Star: return "'*'";
    case Tok::Slash: return "'/'";
    case Tok::Percent: return "'%'";
    case Tok::LBrace: return "'{'";
    case Tok::RBrace: return "'}'";
    case Tok::Colon: return "':'";
    case Tok::Compare: return "a comparison";
    case Tok::End: return "the end of a statement";
    case Tok::Eos: return "the end of the input";
    }
    return "?";
}

struct Token {
    Tok kind;
    Loc loc;
    std::string text;
    double number = 0.0;
};

// Newlines end statements at the top level and directly inside braces (a block's statements), not
// inside parentheses or square brackets, so calls and lists may span lines.
class Lexer {
public:
    explicit Lexer(const Source& src) : src_(src) {}

    Token next() {
        for (;;) {
            skipBlanks();
            if (pos_ >= text().size()) return {Tok::Eos, here(), ""};
            const char c = text()[pos_];
            if (c == '\n' || c == ';') {
                Token t{Tok::End, here(), ""};
                advance();
                if (open_.empty() || open_.back() == '{') return t;
                continue;
            }
            break;
        }
        const Loc loc = here();
        const char c = text()[pos_];
        auto single = [&](Tok kind) {
            advance();
            return Token{kind, loc, std::string(1, c)};
        };
        auto close = [&](Tok kind) {
            if (!open_.empty()) open_.pop_back();
            return single(kind);
        };
        auto compare = [&](char code, std::size_t length) {
            for (std::size_t i = 0; i < length; ++i) advance();
            return Token{Tok::Compare, loc, std::string(1, code)};
        };
        const char after = pos_ + 1 < text().size() ? text()[pos_ + 1] : '\0';
        switch (c) {
        case '(': open_.push_back(c); return single(Tok::LParen);
        case '[': open_.push_back(c); return single(Tok::LBracket);
        case '{': open_.push_back(c); return single(Tok::LBrace);
        case ')': return close(Tok::RParen);
        case ']': return close(Tok::RBracket);
        case '}': return close(Tok::RBrace);
        case ',': return single(Tok::Comma);
        case ':': return single(Tok::Colon);
        case '%': return single(Tok::Percent);
        case '<': return after == '=' ? compare('l', 2) : compare('<', 1);
        case '>': return after == '=' ? compare('g', 2) : compare('>', 1);
        case '!':
            if (after == '=') return compare('n', 2);
            fail(src_, loc, "'!' is not an operator: write 'not' (or '!=' to compare)");
        case '=':
            if (after == '=') return compare('e', 2);
            return single(Tok::Equals);
        case '-': return single(Tok::Minus);
        case '+': return single(Tok::Plus);
        case '*': return single(Tok::Star);
        case '/': return single(Tok::Slash);
        case '"': return string(loc);
        default: break;
        }
        if (std::isdigit(static_cast<unsigned char>(c)) || c == '.') return number(loc);
        if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') {
            std::string id;
            while (pos_ < text().size() &&
                   (std::isalnum(static_cast<unsigned char>(text()[pos_])) || text()[pos_] == '_'))
                id += text()[pos_], advance();
            return {Tok::Ident, loc, id};
        }
        fail(src_, loc, "unexpected character " + printable(std::string_view(&c, 1)));
    }

private:
    const std::string& text() const { return src_.text; }
    Loc here() const { return {line_, col_}; }
    void advance() {
        if (text()[pos_] == '\n')
            ++line_, col_ = 1;
        else
            ++col_;
        ++pos_;
    }
    void skipBlanks() {
        while (pos_ < text().size()) {
            const char c = text()[pos_];
            if (c == '#') {
                while (pos_ < text().size() && text()[pos_] != '\n') advance();
            } else if (c == ' ' || c == '\t' || c == '\r') {
                advance();
            } else {
                break;
            }
        }
    }
    Token string(Loc loc) {
        advance();
        std::string value;
        while (pos_ < text().size() && text()[pos_] != '"' && text()[pos_] != '\n')
            value += text()[pos_], advance();
        if (pos_ >= text().size() || text()[pos_] != '"') fail(src_, loc, "unterminated string");
        advance();
        return {Tok::String, loc, value};
    }
    Token number(Loc loc) {
        const size_t start = pos_;
        while (pos_ < text().size() && (std::isdigit(static_cast<unsigned char>(text()[pos_])) ||
                                        text()[pos_] == '.' || text()[pos_] == 'e' || text()[pos_] == 'E' ||
                                        ((text()[pos_] == '-' || text()[pos_] == '+') &&
                                         (text()[pos_ - 1] == 'e' || text()[pos_ - 1] == 'E'))))
            advance();
        const std::string lit = text().substr(start, pos_ - start);
        double value = 0.0;
        auto [end, ec] = std::from_chars(lit.data(), lit.data() + lit.size(), value);
        if (ec != std::errc() || end != lit.data() + lit.size())
            fail(src_, loc, "malformed number " + printable(lit));
        return {Tok::Number, loc, lit, value};
    }

    const Source& src_;
    size_t pos_ = 0;
    int line_ = 1, col_ = 1;
    std::string open_;  ///< the brackets open here, innermost last
};

bool isKeyword(const std::string& word) {
    static const char* const kKeywords[] = {"if",  "then", "else", "for", "in",
                                            "and", "or",   "not",  "def", "import"};
    return std::any_of(std::begin(kKeywords), std::end(kKeywords), [&](const char* k) { return word == k; });
}

class Parser {
public:
    explicit Parser(const Source& src) : src_(src), lexer_(src) { tok_ = lexer_.next(); }

    Program program() {
        Program prog = statements(Tok::Eos);
        prog.end = tok_.loc;
        return prog;
    }

private:
    Token take() {
        Token t = std::move(tok_);
        tok_ = lexer_.next();
        return t;
    }
    // The token at hand, as an error names it.
    std::string found() const {
        return tok_.kind == Tok::Ident || tok_.kind == Tok::Number ? printable(tok_.text)
               : tok_.kind == Tok::Compare                         ? printable(operatorText(tok_.text[0]))
                                                                   : describe(tok_.kind);
    }
    [[noreturn]] void unexpected(const std::string& wanted) {
        fail(src_, tok_.loc, "expected " + wanted + ", found " + found());
    }
    void expect(Tok kind) {
        if (tok_.kind != kind) unexpected(describe(kind));
        take();
    }
    // The bracket that closes one opened at `opened`: where it is missing, the error stands at
    // the opening one, which may be lines before where the parser noticed.
    void expectClosing(Tok kind, const Loc& opened) {
        if (tok_.kind == kind) {
            take();
            return;
        }
        const char* opener = kind == Tok::RParen ? "'('" : kind == Tok::RBracket ? "'['" : "'{'";
        fail(src_, opened,
             std::string("this ") + opener + " is not closed: expected " + describe(kind) + " before " + found() +
                 (tok_.kind == Tok::Eos ? std::string()
                                        : " at line " + std::to_string(tok_.loc.line) + ", column " +
                                              std::to_string(tok_.loc.col)));
    }
    bool atKeyword(const char* word) const { return tok_.kind == Tok::Ident && tok_.text == word; }
    void expectKeyword(const char* word) {
        if (!atKeyword(word)) unexpected(printable(word));
        take();
    }
    std::string name(const char* what) {
        if (tok_.kind != Tok::Ident || isKeyword(tok_.text)) unexpected(what);
        return take().text;
    }

    // Statements up to `end` (the input's end, or a block's '}'), the last expression their result.
    Block statements(Tok end) {
        Block block;
        for (;;) {
            while (tok_.kind == Tok::End) take();
            if (tok_.kind == end) break;
            const Loc loc = tok_.loc;
            if (atKeyword("def")) {
                block.statements.push_back(def());
            } else if (atKeyword("import")) {
                take();
                const Loc open = tok_.loc;
                expect(Tok::LParen);
                if (tok_.kind != Tok::String) unexpected("the file to import, a string");
                block.statements.push_back({Statement::Kind::Import, take().text, nullptr, {}, loc});
                expectClosing(Tok::RParen, open);
            } else {
                ExprPtr e = expr();
                if (tok_.kind == Tok::Equals) {
                    if (e->kind != Expr::Kind::Name)
                        fail(src_, tok_.loc, "only a name can be bound with '='");
                    take();
                    while (tok_.kind == Tok::End) take();  // the value may start on the next line
                    block.statements.push_back({Statement::Kind::Bind, e->text, expr(), {}, loc});
                } else {
                    if (block.result)
                        fail(src_, loc,
                             "a second model expression: bind it with 'name = ...' or combine the two with "
                             "union(...)");
                    block.result = std::move(e);
                }
            }
            if (tok_.kind != Tok::End && tok_.kind != end) unexpected("a new line or ';'");
        }
        return block;
    }

    // def NAME(p, q = default, ...) = body
    Statement def() {
        Statement s{Statement::Kind::Def, "", nullptr, {}, take().loc};
        s.name = name("the function's name");
        const Loc open = tok_.loc;
        expect(Tok::LParen);
        while (tok_.kind != Tok::RParen) {
            ParamDecl p;
            p.loc = tok_.loc;
            p.name = name("a parameter's name");
            for (const ParamDecl& q : s.params)
                if (q.name == p.name) fail(src_, p.loc, "parameter " + printable(p.name) + " is named twice");
            if (tok_.kind == Tok::Equals) take(), p.defaultValue = expr();
            if (!p.defaultValue && !s.params.empty() && s.params.back().defaultValue)
                fail(src_, p.loc, "parameter " + printable(p.name) + " needs a default: it follows one that has one");
            s.params.push_back(std::move(p));
            if (tok_.kind != Tok::Comma) break;
            take();
        }
        expectClosing(Tok::RParen, open);
        expect(Tok::Equals);
        while (tok_.kind == Tok::End) take();  // the body may start on the next line
        s.value = expr();
        return s;
    }

    // Lowest first: or, and, not, a comparison, sums, products, negation, indexing.
    ExprPtr expr() { return chain(&Parser::conjunction, "or", '|'); }

    ExprPtr ifExpr() {
        const Nested nested(*this);
        auto e = node(Expr::Kind::If, take().loc);
        e->items.push_back(expr());
        expectKeyword("then");
        e->items.push_back(expr());
        expectKeyword("else");
        e->items.push_back(expr());
        return e;
    }

    // for NAME in SEQUENCE [if FILTER]: BODY
    ExprPtr forExpr() {
        const Nested nested(*this);
        auto e = node(Expr::Kind::For, take().loc);
        e->text = name("the loop's variable");
        expectKeyword("in");
        e->items.push_back(expr());
        ExprPtr filter;
        if (atKeyword("if")) take(), filter = expr();
        expect(Tok::Colon);
        e->items.push_back(expr());
        if (filter) e->items.push_back(std::move(filter));
        return e;
    }

    ExprPtr conjunction() { return chain(&Parser::negation, "and", '&'); }

    // A chain of one keyword operator (or, and).
    ExprPtr chain(ExprPtr (Parser::*operand)(), const char* word, char code) {
        ExprPtr first = (this->*operand)();
        if (!atKeyword(word)) return first;
        auto e = node(Expr::Kind::Binary, tok_.loc);
        e->items.push_back(std::move(first));
        while (atKeyword(word)) {
            e->opLocs.push_back(take().loc);
            e->text += code;
            e->items.push_back((this->*operand)());
        }
        return e;
    }

    ExprPtr negation() {
        if (!atKeyword("not")) return comparison();
        const Nested nested(*this);
        auto e = node(Expr::Kind::Not, take().loc);
        e->items.push_back(negation());
        return e;
    }

    // One comparison, not a chain: `a < b < c` is an error rather than a surprise.
    ExprPtr comparison() {
        ExprPtr first = sum();
        if (tok_.kind != Tok::Compare) return first;
        auto e = node(Expr::Kind::Binary, tok_.loc);
        e->opLocs.push_back(tok_.loc);
        e->text = take().text;
        e->items.push_back(std::move(first));
        e->items.push_back(sum());
        if (tok_.kind == Tok::Compare)
            fail(src_, tok_.loc, "comparisons do not chain: write 'a < b and b < c'");
        return e;
    }

    // Sums of products: each chain one node, its operators in order; the first operator's place
    // is the expression's.
    ExprPtr sum() { return chain(&Parser::term, {Tok::Plus, Tok::Minus}); }
    ExprPtr term() { return chain(&Parser::unary, {Tok::Star, Tok::Slash, Tok::Percent}); }

    ExprPtr chain(ExprPtr (Parser::*operand)(), std::initializer_list<Tok> ops) {
        auto isOp = [&] { return std::find(ops.begin(), ops.end(), tok_.kind) != ops.end(); };
        ExprPtr first = (this->*operand)();
        if (!isOp()) return first;
        auto e = node(Expr::Kind::Binary, tok_.loc);
        e->items.push_back(std::move(first));
        while (isOp()) {
            e->opLocs.push_back(tok_.loc);
            e->text += take().text;
            e->items.push_back((this->*operand)());
        }
        return e;
    }

    // Counts one level of nesting for as long as it lives.
    class Nested {
    public:
        explicit Nested(Parser& p) : p_(p) {
            if (++p_.nesting_ > kMaxNesting)
                fail(p_.src_, p_.tok_.loc, "nested deeper than " + std::to_string(kMaxNesting) + " levels");
        }
        ~Nested() { --p_.nesting_; }
        Nested(const Nested&) = delete;
        Nested& operator=(const Nested&) = delete;

    private:
        Parser& p_;
    };

    static ExprPtr node(Expr::Kind kind, Loc loc) {
        auto e = std::make_unique<Expr>();
        e->kind = kind;
        e->loc = loc;
        return e;
    }

    ExprPtr unary() {
        if (tok_.kind != Tok::Minus) return postfix();
        const Nested nested(*this);
        const Loc loc = take().loc;
        ExprPtr operand = unary();
        if (operand->kind == Expr::Kind::Number) {  // a negative literal
            operand->number = -operand->number;
            operand->loc = loc;
            return operand;
        }
        auto e = node(Expr::Kind::Negate, loc);
        e->items.push_back(std::move(operand));
        return e;
    }

    // An item of a list or vector: xs[i], xs[i][j].
    ExprPtr postfix() {
        ExprPtr e = primary();
        int depth = 0;
        while (tok_.kind == Tok::LBracket) {
            if (++depth + nesting_ > kMaxNesting)
                fail(src_, tok_.loc, "nested deeper than " + std::to_string(kMaxNesting) + " levels");
            auto index = node(Expr::Kind::Index, take().loc);
            index->items.push_back(std::move(e));
            index->items.push_back(expr());
            expectClosing(Tok::RBracket, index->loc);
            e = std::move(index);
        }
        return e;
    }

    // `if` and `for` reach as far right as they can: `1 + if c then 2 else 3 + 4` adds 7 or 2.
    ExprPtr primary() {
        if (atKeyword("if")) return ifExpr();
        if (atKeyword("for")) return forExpr();
        const Nested nested(*this);
        const Loc loc = tok_.loc;
        switch (tok_.kind) {
        case Tok::LParen: {
            take();
            ExprPtr inner = expr();
            expectClosing(Tok::RParen, loc);
            return inner;
        }
        case Tok::LBrace: {
            take();
            auto e = node(Expr::Kind::Block, loc);
            e->block = std::make_unique<Block>(statements(Tok::RBrace));
            if (!e->block->result) fail(src_, tok_.loc, "a block ends with the expression that is its value");
            expectClosing(Tok::RBrace, loc);
            return e;
        }
        case Tok::Number: {
            auto e = node(Expr::Kind::Number, loc);
            e->number = take().number;
            return e;
        }
        case Tok::String: {
            auto e = node(Expr::Kind::String, loc);
            e->text = take().text;
            return e;
        }
        case Tok::LBracket: {
            take();
            auto e = node(Expr::Kind::List, loc);
            while (tok_.kind != Tok::RBracket) {
                e->items.push_back(expr());
                if (tok_.kind != Tok::Comma) break;
                take();
            }
            expectClosing(Tok::RBracket, loc);
            return e;
        }
        case Tok::Ident: {
            if (isKeyword(tok_.text)) unexpected("an expression");
            auto e = node(Expr::Kind::Name, loc);
            e->text = take().text;
            if (tok_.kind != Tok::LParen) return e;
            e->kind = Expr::Kind::Call;
            const Loc open = take().loc;
            while (tok_.kind != Tok::RParen) {
                e->args.push_back(arg());
                if (tok_.kind != Tok::Comma) break;
                take();
            }
            expectClosing(Tok::RParen, open);
            return e;
        }
        default: unexpected("an expression");
        }
    }

    Arg arg() {
        Arg a;
        a.loc = tok_.loc;
        a.value = expr();
        if (tok_.kind == Tok::Equals) {
            if (a.value->kind != Expr::Kind::Name)
                fail(src_, tok_.loc, "an argument's name must be a plain name");
            take();
            a.name = a.value->text;
            a.value = expr();
        }
        return a;
    }

    const Source& src_;
    Lexer lexer_;
    Token tok_;
    int nesting_ = 0;
};

}  // namespace

std::string operatorText(char op) {
    switch (op) {
    case 'l': return "<=";
    case 'g': return ">=";
    case 'e': return "==";
    case 'n': return "!=";
    case '&': return "and";
    case '|': return "or";
    default: return std::string(1, op);
    }
}

// Each level of nesting is a dozen frames of the descent (larger under AddressSanitizer): on a
// stack sized for kMaxNesting levels whatever thread calls.
Program parse(const Source& source) {
    return onLargeStack(std::size_t(256) << 20, [&] { return Parser(source).program(); });
}

}  // namespace volt::lang
