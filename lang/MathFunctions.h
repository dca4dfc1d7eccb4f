#pragma once
// The usual math functions, for both languages' tables (csg/Functions.cpp,
// texture/TextureFunctions.cpp): angles in degrees, as rotate() takes them.
//
//   sin(a) cos(a) tan(a)   asin(x) acos(x) atan(x) atan2(y, x)  (degrees in and out)
//   sqrt(x) abs(x) floor(x) ceil(x) round(x) exp(x) log(x) pow(base, exponent)
//   min(a, b, ...) max(a, b, ...)   (a list given is its items: max(for i in xs: f(i)))
//   range(stop) range(start, stop, step = 1): start, start + step, ... short of stop (a million at most)
//   len(list): how many items a list has (3 for a vector)
//
// A result that is not a finite number (sqrt(-1), log(0), pow(10, 400)) is an error at the call.
//
//   static const lang::FunctionTable table = lang::withMath({{"sphere", ...}, ...});

#include "lang/Evaluator.h"

namespace volt::lang {

/// `own` with the math functions added; a name in both is a programming error (throws
/// std::logic_error when the table is built).
FunctionTable withMath(FunctionTable own);

}  // namespace volt::lang
