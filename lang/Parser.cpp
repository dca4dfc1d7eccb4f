#include "lang/Parser.h"

#include "util/InputChecks.h"

#include <cctype>
#include <charconv>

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

// Newlines end statements only outside brackets, so calls may span lines.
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
                if (depth_ == 0) return t;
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
        switch (c) {
        case '(': ++depth_; return single(Tok::LParen);
        case '[': ++depth_; return single(Tok::LBracket);
        case ')':
            if (depth_ > 0) --depth_;
            return single(Tok::RParen);
        case ']':
            if (depth_ > 0) --depth_;
            return single(Tok::RBracket);
        case ',': return single(Tok::Comma);
        case '=': return single(Tok::Equals);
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
            fail(src_, loc, "malformed number '" + lit + "'");
        return {Tok::Number, loc, lit, value};
    }

    const Source& src_;
    size_t pos_ = 0;
    int line_ = 1, col_ = 1, depth_ = 0;
};

class Parser {
public:
    explicit Parser(const Source& src) : src_(src), lexer_(src) { tok_ = lexer_.next(); }

    Program program() {
        Program prog;
        for (;;) {
            while (tok_.kind == Tok::End) take();
            if (tok_.kind == Tok::Eos) break;
            const Loc loc = tok_.loc;
            ExprPtr e = expr();
            if (tok_.kind == Tok::Equals) {
                if (e->kind != Expr::Kind::Name) fail(src_, tok_.loc, "only a name can be bound with '='");
                take();
                prog.bindings.push_back({e->text, expr(), loc});
            } else {
                if (prog.result)
                    fail(src_, loc,
                         "a second model expression: bind it with 'name = ...' or combine the two with "
                         "union(...)");
                prog.result = std::move(e);
            }
            if (tok_.kind != Tok::End && tok_.kind != Tok::Eos) unexpected("a new line or ';'");
        }
        if (!prog.result) fail(src_, tok_.loc, "no model expression (only bindings and settings)");
        return prog;
    }

private:
    Token take() {
        Token t = std::move(tok_);
        tok_ = lexer_.next();
        return t;
    }
    [[noreturn]] void unexpected(const std::string& wanted) {
        fail(src_, tok_.loc,
             "expected " + wanted + ", found " +
                 (tok_.kind == Tok::Ident || tok_.kind == Tok::Number ? "'" + tok_.text + "'"
                                                                      : describe(tok_.kind)));
    }
    void expect(Tok kind) {
        if (tok_.kind != kind) unexpected(describe(kind));
        take();
    }

    // Sums of products: each chain one node, its operators in order; the first operator's place
    // is the expression's.
    ExprPtr expr() { return chain(&Parser::term, Tok::Plus, Tok::Minus); }
    ExprPtr term() { return chain(&Parser::unary, Tok::Star, Tok::Slash); }

    ExprPtr chain(ExprPtr (Parser::*operand)(), Tok op1, Tok op2) {
        ExprPtr first = (this->*operand)();
        if (tok_.kind != op1 && tok_.kind != op2) return first;
        auto e = std::make_unique<Expr>();
        e->kind = Expr::Kind::Binary;
        e->loc = tok_.loc;
        e->items.push_back(std::move(first));
        while (tok_.kind == op1 || tok_.kind == op2) {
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

    ExprPtr unary() {
        if (tok_.kind != Tok::Minus) return primary();
        const Nested nested(*this);
        auto e = std::make_unique<Expr>();
        e->loc = take().loc;
        ExprPtr operand = unary();
        if (operand->kind == Expr::Kind::Number) {  // a negative literal
            operand->number = -operand->number;
            operand->loc = e->loc;
            return operand;
        }
        e->kind = Expr::Kind::Negate;
        e->items.push_back(std::move(operand));
        return e;
    }

    ExprPtr primary() {
        const Nested nested(*this);
        auto e = std::make_unique<Expr>();
        e->loc = tok_.loc;
        switch (tok_.kind) {
        case Tok::LParen: {
            take();
            ExprPtr inner = expr();
            expect(Tok::RParen);
            return inner;
        }
        case Tok::Number:
            e->kind = Expr::Kind::Number;
            e->number = take().number;
            return e;
        case Tok::String:
            e->kind = Expr::Kind::String;
            e->text = take().text;
            return e;
        case Tok::LBracket:
            take();
            e->kind = Expr::Kind::Vector;
            while (tok_.kind != Tok::RBracket) {
                e->items.push_back(expr());
                if (tok_.kind != Tok::Comma) break;
                take();
            }
            expect(Tok::RBracket);
            return e;
        case Tok::Ident:
            e->text = take().text;
            if (tok_.kind != Tok::LParen) {
                e->kind = Expr::Kind::Name;
                return e;
            }
            e->kind = Expr::Kind::Call;
            take();
            while (tok_.kind != Tok::RParen) {
                e->args.push_back(arg());
                if (tok_.kind != Tok::Comma) break;
                take();
            }
            expect(Tok::RParen);
            return e;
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

Program parse(const Source& source) { return Parser(source).program(); }

}  // namespace volt::lang
