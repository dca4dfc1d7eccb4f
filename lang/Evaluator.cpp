#include "lang/Evaluator.h"

#include "util/InputChecks.h"
#include "util/Suggest.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <stdexcept>

namespace volt::lang {

Param required(const char* name, const Type& type) { return {name, &type, std::nullopt, nullptr}; }
Param optional(const char* name, Value value) {
    const Type* type = typeOf(value);
    return {name, type, std::move(value), nullptr};
}

namespace {

class Evaluator {
public:
    Evaluator(const Source& src, const FunctionTable& table, std::span<const Setting> settings)
        : src_(src), table_(table), settings_(settings) {}

    Value run(const Program& prog, std::map<std::string, Value>& settingsOut,
              std::vector<std::string>* warnings) {
        std::map<std::string, Loc> bound;
        for (const Binding& b : prog.bindings) {
            if (const auto [at, fresh] = bound.emplace(b.name, b.loc); !fresh)
                fail(src_, b.loc,
                     "'" + b.name + "' is already bound at line " + std::to_string(at->second.line) +
                         "; a name is bound once");
            Value v = eval(*b.value);
            if (const Setting* s = setting(b.name)) {
                if (typeOf(v) != s->type)
                    fail(src_, b.value->loc,
                         std::string("setting '") + s->name + "' takes " + s->type->name + ", not " +
                             typeOf(v)->name);
                if (s->positive && !(std::get<double>(v) > 0.0))
                    fail(src_, b.value->loc, std::string("setting '") + s->name + "' must be positive");
                settingsOut[b.name] = std::move(v);
            } else {
                if (table_.count(b.name))
                    fail(src_, b.loc, "'" + b.name + "' is a function and cannot be rebound");
                env_[b.name] = std::move(v);
            }
        }
        Value result = eval(*prog.result);
        if (warnings) unused(prog, *warnings);
        return result;
    }

private:
    // A binding no expression read: a misspelled setting or argument, or a part left out.
    void unused(const Program& prog, std::vector<std::string>& warnings) const {
        std::vector<std::string> meant;
        for (const Setting& s : settings_) meant.push_back(s.name);
        for (const auto& [name, fn] : table_)
            for (const Param& p : fn.params) meant.push_back(p.name);
        for (const Binding& b : prog.bindings) {
            if (setting(b.name) || used_.count(b.name)) continue;
            const std::string near = closestName(b.name, meant);
            const Type* type = typeOf(env_.at(b.name));
            std::string why = "'" + b.name + "' is bound but never used";
            if (!near.empty())
                why += " (did you mean " +
                       std::string(std::any_of(settings_.begin(), settings_.end(),
                                               [&](const Setting& s) { return near == s.name; })
                                       ? "the setting '"
                                       : "the argument '") +
                       near + "'?)";
            else if (std::holds_alternative<Object>(env_.at(b.name)))
                why += ": " + std::string(type->name) + " that is not part of the result";
            warnings.push_back(src_.format(b.loc, "warning: " + why));
        }
    }

    const Setting* setting(const std::string& name) const {
        for (const Setting& s : settings_)
            if (name == s.name) return &s;
        return nullptr;
    }

    Value eval(const Expr& e) {
        switch (e.kind) {
        case Expr::Kind::Number: return e.number;
        case Expr::Kind::String: return e.text;
        case Expr::Kind::Vector: {
            std::vector<Value> items;
            for (const ExprPtr& item : e.items) items.push_back(eval(*item));
            if (!items.empty() && typeOf(items[0]) == &type::Vector) {
                VectorList list;
                for (std::size_t i = 0; i < items.size(); ++i) {
                    if (typeOf(items[i]) != &type::Vector)
                        fail(src_, e.items[i]->loc,
                             std::string("a list holds vectors, not ") + typeOf(items[i])->name);
                    list.push_back(std::get<openvdb::Vec3d>(items[i]));
                }
                return list;
            }
            if (items.size() != 3)
                fail(src_, e.loc, "a vector has 3 numbers, this one has " + std::to_string(items.size()));
            openvdb::Vec3d v;
            for (int i = 0; i < 3; ++i) {
                if (typeOf(items[i]) != &type::Number)
                    fail(src_, e.items[i]->loc,
                         std::string("a vector holds numbers, not ") + typeOf(items[i])->name);
                v[i] = std::get<double>(items[i]);
            }
            return v;
        }
        case Expr::Kind::Name: {
            if (auto it = env_.find(e.text); it != env_.end()) return used_.insert(e.text), it->second;
            std::vector<std::string> names;
            for (const auto& [n, v] : env_) names.push_back(n);
            if (table_.count(e.text))
                fail(src_, e.loc, "'" + e.text + "' is a function: call it as " + e.text + "(...)");
            fail(src_, e.loc, "unknown name '" + e.text + "'" + didYouMean(e.text, names));
        }
        case Expr::Kind::Call: return call(e);
        case Expr::Kind::Binary: {
            Value acc = eval(*e.items[0]);
            for (std::size_t i = 1; i < e.items.size(); ++i)
                acc = arithmetic(e.text[i - 1], e.opLocs[i - 1], false, acc, eval(*e.items[i]));
            return acc;
        }
        case Expr::Kind::Negate: return arithmetic('*', e.loc, true, -1.0, eval(*e.items[0]));
        }
        fail(src_, e.loc, "bad expression");
    }

    // Numbers with numbers; vectors added to and subtracted from vectors, scaled by numbers.
    Value arithmetic(char op, Loc loc, bool negate, const Value& a, const Value& b) {
        const Value r = combine(op, loc, negate, a, b);
        const bool finite = typeOf(r) == &type::Number ? std::isfinite(std::get<double>(r))
                                                       : allFinite(std::get<openvdb::Vec3d>(r));
        if (!finite) fail(src_, loc, "the result is too large to be a number");
        return r;
    }

    Value combine(char op, Loc loc, bool negate, const Value& a, const Value& b) {
        const Type *ta = typeOf(a), *tb = typeOf(b);
        if (ta == &type::Number && tb == &type::Number) {
            const double x = std::get<double>(a), y = std::get<double>(b);
            if (op == '/' && y == 0.0) fail(src_, loc, "division by zero");
            return op == '+' ? x + y : op == '-' ? x - y : op == '*' ? x * y : x / y;
        }
        if (ta == &type::Vector && tb == &type::Vector && (op == '+' || op == '-')) {
            const auto &x = std::get<openvdb::Vec3d>(a), &y = std::get<openvdb::Vec3d>(b);
            return op == '+' ? x + y : x - y;
        }
        if (op == '*' && ta == &type::Number && tb == &type::Vector)
            return std::get<double>(a) * std::get<openvdb::Vec3d>(b);
        if ((op == '*' || op == '/') && ta == &type::Vector && tb == &type::Number) {
            const double y = std::get<double>(b);
            if (op == '/' && y == 0.0) fail(src_, loc, "division by zero");
            return op == '*' ? std::get<openvdb::Vec3d>(a) * y : std::get<openvdb::Vec3d>(a) / y;
        }
        if (negate) fail(src_, loc, std::string("'-' cannot negate ") + tb->name);
        fail(src_, loc, std::string("'") + op + "' cannot combine " + ta->name + " and " + tb->name);
    }

    Value call(const Expr& e) {
        auto fn = table_.find(e.text);
        if (fn == table_.end()) {
            std::vector<std::string> names;
            for (const auto& [n, f] : table_) names.push_back(n);
            fail(src_, e.loc, "unknown function '" + e.text + "'" + didYouMean(e.text, names));
        }
        std::vector<Param> params = fn->second.params;
        std::vector<std::optional<Value>> slots(params.size());
        std::vector<std::string> paramNames;
        for (const Param& p : params) paramNames.push_back(p.name);

        const bool variadic = fn->second.variadic;
        size_t positional = 0;
        for (const Arg& a : e.args) {
            size_t i = 0;
            if (a.name.empty()) {
                i = positional++;
                if (i >= params.size() && variadic) {  // one more of the last parameter
                    slots.emplace_back();
                    params.push_back(params.back());
                }
                if (i >= params.size())
                    fail(src_, a.loc,
                         e.text + "() takes " + std::to_string(params.size()) + " argument(s), given more");
            } else {
                while (i < params.size() && params[i].name != a.name) ++i;
                if (i == params.size())
                    fail(src_, a.loc,
                         e.text + "() has no argument '" + a.name + "'" + didYouMean(a.name, paramNames));
            }
            if (slots[i]) fail(src_, a.loc, e.text + "(): argument '" + params[i].name + "' given twice");
            Value v = eval(*a.value);
            const Param& p = params[i];
            if (typeOf(v) != p.type && typeOf(v) != p.alternative)
                fail(src_, a.value->loc,
                     e.text + "(): '" + p.name + "' takes " + p.type->name +
                         (p.alternative ? std::string(" or ") + p.alternative->name : "") + ", not " +
                         typeOf(v)->name);
            slots[i] = std::move(v);
        }
        Args args;
        if (!src_.isInline) args.baseDir = std::filesystem::path(src_.name).parent_path();
        for (size_t i = 0; i < params.size(); ++i) {
            if (!slots[i] && !params[i].defaultValue)
                fail(src_, e.loc, e.text + "(): missing argument '" + params[i].name + "'");
            args.values.push_back(slots[i] ? *slots[i] : *params[i].defaultValue);
        }
        try {
            return fn->second.build(args);
        } catch (const std::invalid_argument& err) {
            fail(src_, e.loc, e.text + "(): " + err.what());
        }
    }

    const Source& src_;
    const FunctionTable& table_;
    std::span<const Setting> settings_;
    std::map<std::string, Value> env_;
    std::set<std::string> used_;  ///< names an expression read
};

}  // namespace

Value evaluateProgram(const Program& program, const Source& source, const FunctionTable& table,
                      std::span<const Setting> settings, std::map<std::string, Value>& settingsOut,
                      std::vector<std::string>* warnings) {
    return Evaluator(source, table, settings).run(program, settingsOut, warnings);
}

Value evaluateResult(const Program& program, const Source& source, const FunctionTable& table,
                     std::span<const Setting> settings, std::map<std::string, Value>& settingsOut,
                     const Type& want, const std::string& what, std::vector<std::string>* warnings) {
    Value result = evaluateProgram(program, source, table, settings, settingsOut, warnings);
    if (typeOf(result) != &want)
        fail(source, program.result->loc, what + " must be " + want.name + ", not " + typeOf(result)->name);
    return result;
}

}  // namespace volt::lang
