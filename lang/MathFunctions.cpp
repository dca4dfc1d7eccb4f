#include "lang/MathFunctions.h"

#include <cmath>
#include <stdexcept>

namespace volt::lang {
namespace {

constexpr double kDegree = M_PI / 180.0;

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
    };
    for (const auto& [name, f] : math)
        if (!own.emplace(name, f).second)
            throw std::logic_error("lang::withMath: '" + name + "' is defined twice");
    return own;
}

}  // namespace volt::lang
