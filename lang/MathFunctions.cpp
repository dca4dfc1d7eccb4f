#include "lang/MathFunctions.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <stdexcept>

namespace volt::lang {
namespace {

constexpr double kDegree = M_PI / 180.0;
constexpr double kMaxRangeItems = 1e6;

double finite(double v) {
    if (!std::isfinite(v)) throw std::invalid_argument("the result is not a finite number");
    return v;
}

Function unary(double (*f)(double)) {
    return {
        {required("x", type::Number)}, false, [f](const Args& a) -> Value { return finite(f(a.number(0))); }};
}

Function extreme(bool largest) {
    return {
        {required("a", type::Number), required("b", type::Number)}, true, [largest](const Args& a) -> Value {
            double v = a.number(0);
            for (std::size_t i = 1; i < a.values.size(); ++i)
                v = largest ? std::max(v, a.number(i)) : std::min(v, a.number(i));
            return v;
        }};
}

// range(stop), range(start, stop), range(start, stop, step): start, start + step, ... short of stop.
Value range(const Args& a) {
    const bool one = std::isnan(a.number(1));
    const double start = one ? 0.0 : a.number(0), stop = one ? a.number(0) : a.number(1), step = a.number(2);
    if (step == 0.0) throw std::invalid_argument("the step must not be 0");
    const double q = (stop - start) / step;
    // A quotient a rounding error above a whole number (1 / 0.1) does not add an item.
    const double n = q > 0.0 ? (std::isfinite(q) ? std::ceil(q - 1e-9 - 1e-15 * q) : q) : 0.0;
    if (!(n <= kMaxRangeItems))
        throw std::invalid_argument((std::isfinite(n) && n < 1e18
                                         ? "that is " + std::to_string(static_cast<long long>(n)) + " items"
                                         : std::string("that is endless")) +
                                    ", more than the " + std::to_string(static_cast<long>(kMaxRangeItems)) +
                                    " a range may have");
    std::vector<Value> items;
    items.reserve(static_cast<std::size_t>(n));
    for (double i = 0; i < n; ++i) items.emplace_back(start + i * step);
    return makeList(std::move(items));
}

Value length(const Args& a) {
    if (const auto* l = std::get_if<ListPtr>(&a.values[0])) return static_cast<double>((*l)->items.size());
    return 3.0;
}

}  // namespace

FunctionTable withMath(FunctionTable own) {
    const FunctionTable math = {
        {"sin", unary([](double d) { return std::sin(d * kDegree); })},
        {"cos", unary([](double d) { return std::cos(d * kDegree); })},
        {"tan", unary([](double d) { return std::tan(d * kDegree); })},
        {"asin", unary([](double x) { return std::asin(x) / kDegree; })},
        {"acos", unary([](double x) { return std::acos(x) / kDegree; })},
        {"atan", unary([](double x) { return std::atan(x) / kDegree; })},
        {"atan2",
         {{required("y", type::Number), required("x", type::Number)},
          false,
          [](const Args& a) -> Value { return std::atan2(a.number(0), a.number(1)) / kDegree; }}},
        {"sqrt", unary([](double x) { return std::sqrt(x); })},
        {"abs", unary([](double x) { return std::abs(x); })},
        {"floor", unary([](double x) { return std::floor(x); })},
        {"ceil", unary([](double x) { return std::ceil(x); })},
        {"round", unary([](double x) { return std::round(x); })},
        {"exp", unary([](double x) { return std::exp(x); })},
        {"log", unary([](double x) { return std::log(x); })},
        {"pow",
         {{required("base", type::Number), required("exponent", type::Number)},
          false,
          [](const Args& a) -> Value { return finite(std::pow(a.number(0), a.number(1))); }}},
        {"min", extreme(false)},
        {"max", extreme(true)},
        {"range",
         {{required("start", type::Number), optional("stop", std::nan("")), optional("step", 1.0)},
          false,
          range}},
        {"len", {{{"list", &type::List, std::nullopt, &type::Vector}}, false, length}},
    };
    for (const auto& [name, f] : math)
        if (!own.emplace(name, f).second)
            throw std::logic_error("lang::withMath: '" + name + "' is defined twice");
    return own;
}

}  // namespace volt::lang
