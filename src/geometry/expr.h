// f(x, y, z) of an `Implicit` block: parsed once into a compact postfix program for a small
// stack machine, then evaluated as a double, an Interval (bounds over a box), a Dual (exact
// derivatives) or a Dual of Intervals (derivative bounds), all by the one template below.
//
// Grammar (usual precedence; ^ is right-associative and binds tighter than unary minus, so
// -x^2 = -(x^2) and 2^-1 = 0.5, as in most calculators and in POV-Ray's functions):
//   sum     = product { ('+' | '-') product }
//   product = unary { ('*' | '/') unary }
//   unary   = ('-' | '+') unary | power
//   power   = primary [ '^' unary ]
//   primary = number | 'x' | 'y' | 'z' | 'pi' | name '(' sum { ',' sum } ')' | '(' sum ')'
// Functions: sin cos tan exp log sqrt abs (one argument), min max pow (two).
// Constant subexpressions are folded; x^n and pow(x, n) with a constant integer n become an
// integer power, whose interval bound is tight (x^2 over [-1, 2] is [0, 4], not [-2, 4]).
#pragma once

#include <cstdint>
#include <string_view>
#include <vector>

#include "core/error.h"
#include "geometry/dual.h"
#include "geometry/interval.h"

namespace raycast {

enum class Op : std::uint8_t {
    Const, X, Y, Z,                        // push a value
    Add, Sub, Mul, Div, Min, Max, Pow,     // pop b, pop a, push a op b
    Neg, Square, PowInt, Sin, Cos, Tan, Exp, Log, Sqrt, Abs,  // replace the top
};

struct Instruction {
    Op     op;
    int    n = 0;    // the exponent of PowInt
    double c = 0;    // the value of Const
};

struct Expression {
    static constexpr int maxStack = 64;  // operands pending at once; deeper nesting is an error
    static constexpr int maxNesting = 64;        // parentheses, calls, signs and powers inside each other
    static constexpr std::size_t maxLength = 4096;  // characters of the function's text
    std::vector<Instruction> code;       // postfix
    int stackSize = 0;                   // the most operands pending at once

    template <class T>
    T eval(const T& x, const T& y, const T& z) const;
};

// Parses `text`. `start` is where its first character stands in the scene file, so that an
// error (raycast::Error) names the line and column of the offending character itself.
Expression compileExpression(std::string_view text, const SourceLocation& start);

template <class T>
T Expression::eval(const T& x, const T& y, const T& z) const {
    using std::abs, std::cos, std::exp, std::log, std::max, std::min, std::pow, std::sin, std::sqrt, std::tan;
    T stack[maxStack];
    int top = -1;
    for (const Instruction& in : code) {
        switch (in.op) {
            case Op::Const: stack[++top] = T(in.c); break;
            case Op::X: stack[++top] = x; break;
            case Op::Y: stack[++top] = y; break;
            case Op::Z: stack[++top] = z; break;
            case Op::Add: --top; stack[top] = stack[top] + stack[top + 1]; break;
            case Op::Sub: --top; stack[top] = stack[top] - stack[top + 1]; break;
            case Op::Mul: --top; stack[top] = stack[top] * stack[top + 1]; break;
            case Op::Div: --top; stack[top] = stack[top] / stack[top + 1]; break;
            case Op::Min: --top; stack[top] = min(stack[top], stack[top + 1]); break;
            case Op::Max: --top; stack[top] = max(stack[top], stack[top + 1]); break;
            case Op::Pow: --top; stack[top] = pow(stack[top], stack[top + 1]); break;
            case Op::Neg: stack[top] = -stack[top]; break;
            case Op::Square:
                if constexpr (std::is_same_v<T, double>) stack[top] = stack[top] * stack[top];
                else stack[top] = square(stack[top]);
                break;
            case Op::PowInt:
                if constexpr (std::is_same_v<T, double>) stack[top] = std::pow(stack[top], in.n);
                else stack[top] = powInt(stack[top], in.n);
                break;
            case Op::Sin: stack[top] = sin(stack[top]); break;
            case Op::Cos: stack[top] = cos(stack[top]); break;
            case Op::Tan: stack[top] = tan(stack[top]); break;
            case Op::Exp: stack[top] = exp(stack[top]); break;
            case Op::Log: stack[top] = log(stack[top]); break;
            case Op::Sqrt: stack[top] = sqrt(stack[top]); break;
            case Op::Abs: stack[top] = abs(stack[top]); break;
        }
    }
    return stack[0];
}

}  // namespace raycast
