#include "lang/Evaluator.h"

#include "lang/Parser.h"
#include "util/InputChecks.h"
#include "util/LargeStack.h"
#include "util/Suggest.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <memory>
#include <set>
#include <stdexcept>

namespace volt::lang {

Param required(const char* name, const Type& type) { return {name, &type, std::nullopt, nullptr}; }
Param optional(const char* name, Value value) {
    const Type* type = accepts(type::VectorList, value) ? &type::VectorList : typeOf(value);
    return {name, type, std::move(value), nullptr};
}

namespace {

// How deep evaluation may nest (expressions within calls within expressions), on a stack big enough
// for it (util/LargeStack.h); a user function's recursion stops earlier, at kMaxNesting calls. A
// level is an eval() and a call() frame: about 0.5 KB, 2.1 KB under AddressSanitizer, so 20,000
// levels take 10 MB (42 MB).
constexpr int kMaxEvalDepth = 20000;
constexpr std::size_t kEvalStackBytes = std::size_t(128) << 20;
// How much work a model may take: one step per expression evaluated and per list item made, so
// that neither a runaway recursion (f(n - 1) + f(n - 1)) nor lists doubled by `+` can hang the
// build or exhaust memory (10 million items of 48 bytes at most alive).
constexpr double kMaxSteps = 1e7;

std::string describe(const Value& v) {
    if (typeOf(v) != &type::List) return typeOf(v)->name;
    return "a list of " + std::to_string(std::get<ListPtr>(v)->items.size()) + " items";
}

bool isList(const Value& v) { return std::holds_alternative<ListPtr>(v); }

class Evaluator {
public:
    Evaluator(const Source& src, const FunctionTable& table, std::span<const Setting> settings)
        : main_(&src), src_(&src), table_(table), settings_(settings) {}

    Value run(const Program& prog, std::map<std::string, Value>& settingsOut,
              std::vector<std::string>* warnings) {
        settingsOut_ = &settingsOut;
        if (!src_->isInline) importing_.push_back(std::filesystem::weakly_canonical(src_->name));
        Scope global{nullptr, {}};
        statements(prog, global, true);
        if (!prog.result)
            failAt(prog.end, [&] { return "no model expression (only bindings and settings)"; });
        Value result = eval(*prog.result, global);
        if (warnings) {
            unused(prog, global);
            *warnings = std::move(warnings_);
        }
        return result;
    }

private:
    struct Scope;
    struct UserFunction {
        const Statement* def;
        const Source* src;
        Scope* scope;  ///< where it was defined; functions are not values, so it outlives every call
    };
    struct Entry {
        std::variant<Value, UserFunction> what;
        const Statement* origin;  ///< null for a parameter or a loop's variable
        const Source* src;
        bool used = false;
    };
    struct Scope {
        Scope* parent;
        std::map<std::string, Entry> names;
    };
    struct Module {
        Source src;
        Program prog;
        Scope scope{nullptr, {}};
    };

    // Switches the file that locations refer to while a function body or an imported file runs.
    class InSource {
    public:
        InSource(Evaluator& e, const Source* s) : e_(e), old_(e.src_) { e_.src_ = s; }
        ~InSource() { e_.src_ = old_; }
        InSource(const InSource&) = delete;
        InSource& operator=(const InSource&) = delete;

    private:
        Evaluator& e_;
        const Source* old_;
    };

    class Depth {
    public:
        Depth(Evaluator& e, Loc loc) : e_(e) {
            if (++e_.depth_ > kMaxEvalDepth)
                e_.failAt(loc, [] {
                    return "evaluation nested deeper than " + std::to_string(kMaxEvalDepth) + " levels";
                });
        }
        ~Depth() { --e_.depth_; }
        Depth(const Depth&) = delete;
        Depth& operator=(const Depth&) = delete;

    private:
        Evaluator& e_;
    };

    // Fails at `loc` in the current file with the message `make()` builds, out of line: the strings
    // of a message then take no room in the frames of the evaluator's recursion.
    template <typename Make>
    [[noreturn, gnu::noinline, gnu::cold]] void failAt(Loc loc, const Make& make) const {
        fail(*src_, loc, make());
    }

    void spend(std::size_t steps, Loc loc) {
        steps_ += double(steps);
        if (steps_ > kMaxSteps)
            failAt(loc, [&] {
                return "the model takes more than 10,000,000 steps to evaluate (a loop or a recursion too "
                       "large?)";
            });
    }

    Entry* find(Scope& scope, const std::string& name) {
        for (Scope* s = &scope; s; s = s->parent)
            if (auto it = s->names.find(name); it != s->names.end()) return &it->second;
        return nullptr;
    }

    [[gnu::noinline]] void bind(Scope& scope, const std::string& name, Entry entry, Loc loc) {
        if (table_.count(name))
            failAt(loc, [&] { return printable(name) + " is a function and cannot be rebound"; });
        auto [at, fresh] = scope.names.emplace(name, std::move(entry));
        if (fresh) return;
        const Entry& old = at->second;
        if (old.origin == entry.origin && old.src == entry.src) return;  // one file imported twice
        std::string where = old.origin ? "line " + std::to_string(old.origin->loc.line) : "this scope";
        if (old.src != src_) where = old.src->name + ":" + std::to_string(old.origin->loc.line);
        failAt(loc, [&] { return printable(name) + " is already bound at " + where + "; a name is bound once"; });
    }

    [[gnu::noinline]] void statements(const Block& block, Scope& scope, bool fileLevel) {
        for (const Statement& s : block.statements) {
            switch (s.kind) {
            case Statement::Kind::Bind: {
                Value v = eval(*s.value, scope);
                if (const Setting* setting = this->setting(s.name)) {
                    if (!fileLevel)
                        failAt(s.loc, [&] {
                            return printable(s.name) + " is a setting: set it at the top of the file";
                        });
                    check(*setting, v, s.value->loc);
                    if (src_ == main_)
                        (*settingsOut_)[s.name] = std::move(v);  // an imported file's are its own
                    break;
                }
                bind(scope, s.name, {std::move(v), &s, src_}, s.loc);
                break;
            }
            case Statement::Kind::Def:
                bind(scope, s.name, {UserFunction{&s, src_, &scope}, &s, src_}, s.loc);
                break;
            case Statement::Kind::Import: import(s, scope); break;
            }
        }
    }

    void check(const Setting& s, const Value& v, Loc loc) const {
        if (typeOf(v) != s.type)
            failAt(loc, [&] {
                return std::string("setting '") + s.name + "' takes " + s.type->name + ", not " + describe(v);
            });
        if (s.positive && !(std::get<double>(v) > 0.0))
            failAt(loc, [&] { return std::string("setting '") + s.name + "' must be positive"; });
    }

    // The file's bindings and functions, evaluated once however often it is imported.
    [[gnu::noinline]] void import(const Statement& s, Scope& scope) {
        const std::filesystem::path dir =
            src_->isInline ? std::filesystem::path() : std::filesystem::path(src_->name).parent_path();
        const std::filesystem::path file = dir / s.name;
        const std::filesystem::path key = std::filesystem::weakly_canonical(file);
        if (auto at = std::find(importing_.begin(), importing_.end(), key); at != importing_.end()) {
            std::string chain;
            for (auto it = at; it != importing_.end(); ++it) chain += it->filename().string() + " -> ";
            failAt(s.loc, [&] { return "import cycle: " + chain + key.filename().string(); });
        }
        auto found = modules_.find(key);
        if (found == modules_.end()) {
            auto module = std::make_unique<Module>();
            try {
                module->src = loadSource(file.string());
            } catch (const Error& e) {
                failAt(s.loc, [&] { return std::string("import(): ") + e.what(); });
            }
            module->prog = parse(module->src);
            importing_.push_back(key);
            {
                const InSource in(*this, &module->src);
                statements(module->prog, module->scope, true);
            }
            importing_.pop_back();
            found = modules_.emplace(key, std::move(module)).first;
        }
        for (const auto& [name, entry] : found->second->scope.names) {
            Entry copy = entry;
            copy.used = true;  // a library's names are offered, not each a promise to use
            bind(scope, name, std::move(copy), s.loc);
        }
    }

    // A binding or function of the file no expression read: a misspelled setting or argument, or a
    // part left out.
    [[gnu::noinline]] void unused(const Block& block, Scope& scope) {
        std::vector<std::string> meant;
        for (const Setting& s : settings_) meant.push_back(s.name);
        for (const auto& [name, fn] : table_)
            for (const Param& p : fn.params) meant.push_back(p.name);
        for (const Statement& s : block.statements) {
            if (s.kind == Statement::Kind::Import || (s.kind == Statement::Kind::Bind && setting(s.name)))
                continue;
            const Entry& e = scope.names.at(s.name);
            if (e.used || e.origin != &s || !warned_.insert(&s).second) continue;
            std::string why;
            if (s.kind == Statement::Kind::Def) {
                why = "function " + printable(s.name) + " is defined but never called";
            } else {
                why = printable(s.name) + " is bound but never used";
                const std::string near = closestName(s.name, meant);
                const Value& v = std::get<Value>(e.what);
                if (!near.empty())
                    why += " (did you mean " +
                           std::string(setting(near) ? "the setting '" : "the argument '") + near + "'?)";
                else if (std::holds_alternative<Object>(v))
                    why += ": " + std::string(typeOf(v)->name) + " that is not part of the result";
            }
            warnings_.push_back(src_->format(s.loc, "warning: " + why));
        }
    }

    const Setting* setting(const std::string& name) const {
        for (const Setting& s : settings_)
            if (name == s.name) return &s;
        return nullptr;
    }

    // eval() and what it calls on the way down (call, callUser, binary, ...) are the recursion of a
    // deep model: each handler is kept out of line, and each message is built out of line, so that
    // a level of nesting costs only the frames it uses (a few hundred bytes, 20 times more when
    // inlined, and more under AddressSanitizer).
    Value eval(const Expr& e, Scope& scope) {
        const Depth depth(*this, e.loc);
        spend(1, e.loc);
        switch (e.kind) {
        case Expr::Kind::Number: return e.number;
        case Expr::Kind::String: return e.text;
        case Expr::Kind::List: return list(e, scope);
        case Expr::Kind::Name: return name(e, scope);
        case Expr::Kind::Call: return call(e, scope);
        case Expr::Kind::Binary: return binary(e, scope);
        case Expr::Kind::Negate: return negate(e, scope);
        case Expr::Kind::Not: return truth(eval(*e.items[0], scope), e.items[0]->loc, "not") ? 0.0 : 1.0;
        case Expr::Kind::If:
            return eval(*e.items[truth(eval(*e.items[0], scope), e.items[0]->loc, "if") ? 1 : 2], scope);
        case Expr::Kind::For: return loop(e, scope);
        case Expr::Kind::Index: return index(e, scope);
        case Expr::Kind::Block: return block(e, scope);
        }
        failAt(e.loc, [&] { return "bad expression"; });
    }

    [[gnu::noinline]] Value negate(const Expr& e, Scope& scope) {
        return arithmetic('*', e.loc, true, -1.0, eval(*e.items[0], scope));
    }

    [[gnu::noinline]] Value block(const Expr& e, Scope& scope) {
        Scope local{&scope, {}};
        statements(*e.block, local, false);
        Value v = eval(*e.block->result, local);
        if (src_ == main_) unused(*e.block, local);
        return v;
    }

    // Three numbers are a vector; anything else a list.
    [[gnu::noinline]] Value list(const Expr& e, Scope& scope) {
        std::vector<Value> items;
        for (const ExprPtr& item : e.items) items.push_back(eval(*item, scope));
        if (items.size() == 3 && std::all_of(items.begin(), items.end(),
                                             [](const Value& v) { return typeOf(v) == &type::Number; }))
            return openvdb::Vec3d(std::get<double>(items[0]), std::get<double>(items[1]),
                                  std::get<double>(items[2]));
        return makeList(std::move(items));
    }

    [[gnu::noinline]] Value name(const Expr& e, Scope& scope) {
        if (Entry* entry = find(scope, e.text)) {
            if (const Value* v = std::get_if<Value>(&entry->what)) return entry->used = true, *v;
            failAt(e.loc, [&] { return printable(e.text) + " is a function: call it as " + plain(e.text, 40) + "(...)"; });
        }
        if (table_.count(e.text))
            failAt(e.loc, [&] { return printable(e.text) + " is a function: call it as " + plain(e.text, 40) + "(...)"; });
        std::vector<std::string> names;
        for (Scope* s = &scope; s; s = s->parent)
            for (const auto& [n, v] : s->names)
                if (std::holds_alternative<Value>(v.what)) names.push_back(n);
        failAt(e.loc, [&] { return "unknown name " + printable(e.text) + didYouMean(e.text, names); });
    }

    [[gnu::noinline]] bool truth(const Value& v, Loc loc, const char* what) const {
        if (typeOf(v) != &type::Number)
            failAt(loc, [&] {
                return std::string("'") + what + "' takes a number (a comparison's 1 or 0), not " +
                       describe(v);
            });
        return std::get<double>(v) != 0.0;
    }

    [[gnu::noinline]] Value binary(const Expr& e, Scope& scope) {
        Value acc = eval(*e.items[0], scope);
        for (std::size_t i = 1; i < e.items.size(); ++i) {
            const char op = e.text[i - 1];
            if (op == '&' || op == '|') {  // short-circuit: the rest is not evaluated once decided
                const bool t = truth(acc, e.items[i - 1]->loc, op == '&' ? "and" : "or");
                if (t == (op == '|')) return t ? 1.0 : 0.0;
                acc = truth(eval(*e.items[i], scope), e.items[i]->loc, op == '&' ? "and" : "or") ? 1.0 : 0.0;
                continue;
            }
            acc = arithmetic(op, e.opLocs[i - 1], false, acc, eval(*e.items[i], scope));
        }
        return acc;
    }

    // Numbers with numbers; vectors added to and subtracted from vectors, scaled by numbers; lists
    // joined by +; comparisons of numbers, and equality of numbers, vectors and strings.
    [[gnu::noinline]] Value arithmetic(char op, Loc loc, bool negate, const Value& a, const Value& b) {
        const Value r = combine(op, loc, negate, a, b);
        const bool finite = typeOf(r) == &type::Number   ? std::isfinite(std::get<double>(r))
                            : typeOf(r) == &type::Vector ? allFinite(std::get<openvdb::Vec3d>(r))
                                                         : true;
        if (!finite) failAt(loc, [&] { return "the result is too large to be a number"; });
        return r;
    }

    [[gnu::noinline]] Value combine(char op, Loc loc, bool negate, const Value& a, const Value& b) {
        const Type *ta = typeOf(a), *tb = typeOf(b);
        if (op == 'e' || op == 'n') {
            const bool comparable =
                ta == tb && (ta == &type::Number || ta == &type::Vector || ta == &type::String);
            if (!comparable)
                failAt(loc, [&] {
                    return "'" + operatorText(op) +
                           "' compares numbers, vectors or strings of one kind, not " + describe(a) +
                           " and " + describe(b);
                });
            const bool equal = ta == &type::Number ? std::get<double>(a) == std::get<double>(b)
                               : ta == &type::Vector
                                   ? std::get<openvdb::Vec3d>(a) == std::get<openvdb::Vec3d>(b)
                                   : std::get<std::string>(a) == std::get<std::string>(b);
            return equal == (op == 'e') ? 1.0 : 0.0;
        }
        if (ta == &type::Number && tb == &type::Number) {
            const double x = std::get<double>(a), y = std::get<double>(b);
            switch (op) {
            case '+': return x + y;
            case '-': return x - y;
            case '*': return x * y;
            case '/':
            case '%':
                if (y == 0.0) failAt(loc, [&] { return "division by zero"; });
                return op == '/' ? x / y : x - y * std::floor(x / y);
            case '<': return x < y ? 1.0 : 0.0;
            case 'l': return x <= y ? 1.0 : 0.0;
            case '>': return x > y ? 1.0 : 0.0;
            case 'g': return x >= y ? 1.0 : 0.0;
            default: break;
            }
        }
        if (ta == &type::Vector && tb == &type::Vector && (op == '+' || op == '-')) {
            const auto &x = std::get<openvdb::Vec3d>(a), &y = std::get<openvdb::Vec3d>(b);
            return op == '+' ? x + y : x - y;
        }
        if (op == '*' && ta == &type::Number && tb == &type::Vector)
            return std::get<double>(a) * std::get<openvdb::Vec3d>(b);
        if ((op == '*' || op == '/') && ta == &type::Vector && tb == &type::Number) {
            const double y = std::get<double>(b);
            if (op == '/' && y == 0.0) failAt(loc, [&] { return "division by zero"; });
            return op == '*' ? std::get<openvdb::Vec3d>(a) * y : std::get<openvdb::Vec3d>(a) / y;
        }
        if (op == '+' && ta == &type::List && tb == &type::List) {
            std::vector<Value> items = std::get<ListPtr>(a)->items;
            const auto& more = std::get<ListPtr>(b)->items;
            spend(items.size() + more.size(), loc);
            items.insert(items.end(), more.begin(), more.end());
            return makeList(std::move(items));
        }
        if (negate) failAt(loc, [&] { return "'-' cannot negate " + describe(b); });
        failAt(loc, [&] {
            return printable(operatorText(op)) + " cannot combine " + describe(a) + " and " + describe(b);
        });
    }

    // The items of a list, or a vector's three numbers.
    [[gnu::noinline]] std::vector<Value> items(const Value& v, Loc loc, const char* what) {
        if (const auto* l = std::get_if<ListPtr>(&v)) {
            spend((*l)->items.size(), loc);
            return (*l)->items;
        }
        if (const auto* x = std::get_if<openvdb::Vec3d>(&v)) return {(*x)[0], (*x)[1], (*x)[2]};
        failAt(loc, [&] { return std::string(what) + " takes a list or a vector, not " + describe(v); });
    }

    [[gnu::noinline]] Value loop(const Expr& e, Scope& scope) {
        std::vector<Value> out;
        for (Value& item : items(eval(*e.items[0], scope), e.items[0]->loc, "'for'")) {
            Scope iteration{&scope, {}};
            iteration.names.emplace(e.text, Entry{std::move(item), nullptr, src_, true});
            if (e.items.size() == 3 && !truth(eval(*e.items[2], iteration), e.items[2]->loc, "if")) continue;
            out.push_back(eval(*e.items[1], iteration));
        }
        return makeList(std::move(out));
    }

    [[gnu::noinline]] Value index(const Expr& e, Scope& scope) {
        const Value seq = eval(*e.items[0], scope);
        const Value i = eval(*e.items[1], scope);
        const auto* list = std::get_if<ListPtr>(&seq);
        if (!list && typeOf(seq) != &type::Vector)
            failAt(e.items[0]->loc, [&] { return "'[...]' takes a list or a vector, not " + describe(seq); });
        const std::size_t size = list ? (*list)->items.size() : 3;
        if (typeOf(i) != &type::Number)
            failAt(e.items[1]->loc, [&] { return "an index is a number, not " + describe(i); });
        const double n = std::get<double>(i);
        if (n != std::floor(n) || n < 0 || n >= double(size))
            failAt(e.items[1]->loc, [&] {
                return "index " + shortNumber(n) + " is not one of the " + std::to_string(size) +
                       " items (0 to " + std::to_string(size) + " - 1)";
            });
        const auto k = static_cast<std::size_t>(n);
        return list ? (*list)->items[k] : Value(std::get<openvdb::Vec3d>(seq)[int(k)]);
    }

    struct Given {
        std::string name;  ///< empty: positional
        Value value;
        Loc loc, valueLoc;
    };

    // The function a call names: the file's or a built-in.
    struct Callee {
        Entry* entry;  ///< a user function's, or null
        const UserFunction* user;
        const Function* builtin;
    };

    [[gnu::noinline]] Callee callee(const Expr& e, Scope& scope) {
        Entry* entry = find(scope, e.text);
        const auto* user = entry ? std::get_if<UserFunction>(&entry->what) : nullptr;
        if (entry && !user) failAt(e.loc, [&] { return printable(e.text) + " is a value, not a function"; });
        if (user) return {entry, user, nullptr};
        auto fn = table_.find(e.text);
        if (fn == table_.end())
            failAt(e.loc, [&] {
                std::vector<std::string> names;
                for (const auto& [n, f] : table_) names.push_back(n);
                for (Scope* s = &scope; s; s = s->parent)
                    for (const auto& [n, v] : s->names)
                        if (std::holds_alternative<UserFunction>(v.what)) names.push_back(n);
                return "unknown function " + printable(e.text) + didYouMean(e.text, names);
            });
        return {nullptr, nullptr, &fn->second};
    }

    [[gnu::noinline]] Value call(const Expr& e, Scope& scope) {
        const Callee f = callee(e, scope);
        const Type* spread = f.builtin && f.builtin->variadic ? f.builtin->params.back().type : nullptr;
        std::vector<Given> given;
        for (const Arg& a : e.args) {
            Value v = eval(*a.value, scope);
            // A list given to a variadic built-in (union, min, ...) is its items: union(for ...).
            if (spread && a.name.empty() && isList(v) && !accepts(*spread, v)) {
                flatten(v, a, given);
                continue;
            }
            given.push_back({a.name, std::move(v), a.loc, a.value->loc});
        }
        if (spread && given.empty() && !e.args.empty())
            failAt(e.args[0].loc, [&] { return plain(e.text, 40) + "(): the list is empty"; });
        if (f.user) return f.entry->used = true, callUser(e, *f.user, std::move(given));
        return callBuiltin(e, *f.builtin, std::move(given));
    }

    [[gnu::noinline]] void flatten(const Value& v, const Arg& a, std::vector<Given>& out) {
        spend(std::get<ListPtr>(v)->items.size(), a.loc);
        for (const Value& item : std::get<ListPtr>(v)->items) {
            if (isList(item))
                flatten(item, a, out);
            else
                out.push_back({"", item, a.loc, a.value->loc});
        }
    }

    // Given arguments in the parameters' slots (grown for a variadic function's extra ones).
    [[gnu::noinline]] std::vector<std::optional<Given>> match(const Expr& e, std::vector<std::string>& names,
                                                              bool variadic, std::vector<Given> given) {
        std::vector<std::optional<Given>> slots(names.size());
        size_t positional = 0;
        for (Given& g : given) {
            size_t i = 0;
            if (g.name.empty()) {
                i = positional++;
                if (i >= names.size() && variadic) {  // one more of the last parameter
                    slots.emplace_back();
                    names.push_back(names.back());
                }
                if (i >= names.size())
                    failAt(g.loc, [&] {
                        return plain(e.text, 40) + "() takes " + std::to_string(names.size()) +
                               " argument(s), given more";
                    });
            } else {
                while (i < names.size() && names[i] != g.name) ++i;
                if (i == names.size())
                    failAt(g.loc, [&] {
                        return plain(e.text, 40) + "() has no argument " + printable(g.name) + didYouMean(g.name, names);
                    });
            }
            if (slots[i])
                failAt(g.loc, [&] { return plain(e.text, 40) + "(): argument " + printable(names[i]) + " given twice"; });
            slots[i] = std::move(g);
        }
        return slots;
    }

    [[gnu::noinline]] Value callBuiltin(const Expr& e, const Function& fn, std::vector<Given> given) {
        std::vector<std::string> names;
        for (const Param& p : fn.params) names.push_back(p.name);
        std::vector<std::optional<Given>> slots = match(e, names, fn.variadic, std::move(given));
        Args args;
        if (!src_->isInline) args.baseDir = std::filesystem::path(src_->name).parent_path();
        for (size_t i = 0; i < slots.size(); ++i) {
            const Param& p = fn.params[std::min(i, fn.params.size() - 1)];
            if (!slots[i]) {
                if (!p.defaultValue)
                    failAt(e.loc, [&] { return plain(e.text, 40) + "(): missing argument " + printable(p.name); });
                args.values.push_back(*p.defaultValue);
                continue;
            }
            if (!accepts(*p.type, slots[i]->value) &&
                !(p.alternative && accepts(*p.alternative, slots[i]->value)))
                failAt(slots[i]->valueLoc, [&] {
                    return e.text +
                           "(): " + (fn.variadic ? "argument " + std::to_string(i + 1) : printable(p.name)) +
                           " takes " + p.type->name +
                           (p.alternative ? std::string(" or ") + p.alternative->name : "") + ", not " +
                           describe(slots[i]->value);
                });
            args.values.push_back(std::move(slots[i]->value));
        }
        try {
            Value v = fn.build(args);
            if (const auto* l = std::get_if<ListPtr>(&v)) spend((*l)->items.size(), e.loc);  // range()
            return v;
        } catch (const std::invalid_argument& err) {
            failAt(e.loc, [&] { return plain(e.text, 40) + "(): " + err.what(); });
        }
    }

    [[gnu::noinline]] Value callUser(const Expr& e, const UserFunction& fn, std::vector<Given> given) {
        std::vector<std::string> names;
        for (const ParamDecl& p : fn.def->params) names.push_back(p.name);
        std::vector<std::optional<Given>> slots = match(e, names, false, std::move(given));
        if (calls_ >= kMaxNesting)
            failAt(e.loc, [&] {
                return plain(e.text, 40) + "(): calls nested deeper than " + std::to_string(kMaxNesting) +
                       " (a recursion that does not end?)";
            });
        for (size_t i = 0; i < slots.size(); ++i)
            if (!slots[i] && !fn.def->params[i].defaultValue)
                failAt(e.loc,
                       [&] { return plain(e.text, 40) + "(): missing argument " + printable(fn.def->params[i].name); });
        ++calls_;
        struct Leave {
            int& n;
            ~Leave() { --n; }
        } leave{calls_};
        const InSource in(*this, fn.src);
        Scope local{fn.scope, {}};
        for (size_t i = 0; i < slots.size(); ++i) {
            Value v = slots[i] ? std::move(slots[i]->value) : eval(*fn.def->params[i].defaultValue, local);
            local.names.emplace(fn.def->params[i].name, Entry{std::move(v), nullptr, src_, true});
        }
        return eval(*fn.def->value, local);
    }

    const Source* main_;
    const Source* src_;  ///< the file whose expression is being evaluated
    const FunctionTable& table_;
    std::span<const Setting> settings_;
    std::map<std::string, Value>* settingsOut_ = nullptr;
    std::map<std::filesystem::path, std::unique_ptr<Module>> modules_;
    std::vector<std::filesystem::path> importing_;  ///< the chain of files being imported
    std::vector<std::string> warnings_;
    std::set<const Statement*> warned_;
    int depth_ = 0, calls_ = 0;
    double steps_ = 0.0;
};

}  // namespace

Value evaluateProgram(const Program& program, const Source& source, const FunctionTable& table,
                      std::span<const Setting> settings, std::map<std::string, Value>& settingsOut,
                      std::vector<std::string>* warnings) {
    return onLargeStack(kEvalStackBytes, [&] {
        return Evaluator(source, table, settings).run(program, settingsOut, warnings);
    });
}

Value evaluateResult(const Program& program, const Source& source, const FunctionTable& table,
                     std::span<const Setting> settings, std::map<std::string, Value>& settingsOut,
                     const Type& want, const std::string& what, std::vector<std::string>* warnings) {
    Value result = evaluateProgram(program, source, table, settings, settingsOut, warnings);
    if (typeOf(result) != &want)
        fail(source, program.result->loc, what + " must be " + want.name + ", not " + describe(result));
    return result;
}

}  // namespace volt::lang
