// The Function expression of Implicit blocks: values, precedence, folding, interval bounds,
// exact derivatives against finite differences, and errors with the column inside the string.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <string>

#include <fmt/core.h>

#include "geometry/expr.h"

namespace raycast {
namespace {

const SourceLocation here{"t.scene", 3, 20};  // the first character of the string

Expression compile(const std::string& text) { return compileExpression(text, here); }
double value(const std::string& text, double x = 0.3, double y = -0.7, double z = 1.9) {
    return compile(text).eval(x, y, z);
}

// "file:line:column: message" of the error, or "no error".
std::string errorOf(const std::string& text) {
    try {
        compile(text);
    } catch (const Error& e) {
        return fmt::format("{}:{}:{}: {}", e.where().file, e.where().line, e.where().column, e.message());
    }
    return "no error";
}

TEST(ExprEval, ArithmeticAndPrecedence) {
    EXPECT_DOUBLE_EQ(value("1 + 2 * 3"), 7);
    EXPECT_DOUBLE_EQ(value("(1 + 2) * 3"), 9);
    EXPECT_DOUBLE_EQ(value("2 ^ 3 ^ 2"), 512);   // right-associative
    EXPECT_DOUBLE_EQ(value("-2 ^ 2"), -4);       // -(2^2)
    EXPECT_DOUBLE_EQ(value("2 ^ -1"), 0.5);
    EXPECT_DOUBLE_EQ(value("8 / 2 / 2"), 2);     // left-associative
    EXPECT_DOUBLE_EQ(value("1 - 2 - 3"), -4);
    EXPECT_DOUBLE_EQ(value("--3"), 3);
    EXPECT_DOUBLE_EQ(value("+x"), 0.3);
    EXPECT_DOUBLE_EQ(value("1.5e1 + .5 + 2."), 17.5);
    EXPECT_DOUBLE_EQ(value("pi"), std::numbers::pi);
}

TEST(ExprEval, VariablesAndFunctions) {
    const double x = 0.3, y = -0.7, z = 1.9;
    EXPECT_DOUBLE_EQ(value("x^2 + y^2 + z^2 - 1"), x * x + y * y + z * z - 1);
    EXPECT_DOUBLE_EQ(value("y^3"), y * y * y);  // integer powers of negative numbers
    EXPECT_DOUBLE_EQ(value("sin(x) + cos(y) + tan(z)"), std::sin(x) + std::cos(y) + std::tan(z));
    EXPECT_DOUBLE_EQ(value("exp(x) * log(z) / sqrt(z)"), std::exp(x) * std::log(z) / std::sqrt(z));
    EXPECT_DOUBLE_EQ(value("abs(y) + min(x, y) + max(x, y)"), 0.7 + y + x);
    EXPECT_DOUBLE_EQ(value("pow(z, 0.5)"), std::sqrt(z));
    EXPECT_DOUBLE_EQ(value("pow(y, 2)"), y * y);
}

TEST(ExprCompile, FoldsConstantsAndIntegerPowers) {
    Expression e = compile("2 * pi * 3 + x^2");
    ASSERT_EQ(e.code.size(), 4u);  // Const, X, Square, Add
    EXPECT_EQ(e.code[0].op, Op::Const);
    EXPECT_DOUBLE_EQ(e.code[0].c, 6 * std::numbers::pi);
    EXPECT_EQ(e.code[2].op, Op::Square);
    EXPECT_EQ(compile("x^3").code[1].op, Op::PowInt);
    EXPECT_EQ(compile("x^1").code.size(), 1u);
    EXPECT_EQ(compile("x^0.5").code[2].op, Op::Pow);
}

// Every interval result must enclose the values at sample points of the argument box.
TEST(ExprInterval, EnclosesSampledValues) {
    const char* functions[] = {
        "x^2 + y^2 + z^2 - 1", "(x^2 + y^2 + z^2 + 0.8)^2 - 4*(x^2 + y^2)", "sin(3*x) * cos(2*y) - z",
        "tan(x) + exp(y) - log(z + 3)", "sqrt(x^2 + 1) / (y - 5)", "abs(x) - min(y, z) + max(x, z)",
        "pow(z + 3, x) - y^3",
    };
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> u(-1.2, 1.2);
    for (const char* text : functions) {
        Expression e = compile(text);
        for (int trial = 0; trial < 200; ++trial) {
            double a[3], b[3];
            for (int k = 0; k < 3; ++k) {
                a[k] = u(rng);
                b[k] = a[k] + 0.5 * std::fabs(u(rng));
            }
            Interval r = e.eval(Interval{a[0], b[0]}, Interval{a[1], b[1]}, Interval{a[2], b[2]});
            for (int s = 0; s <= 4; ++s) {
                const double f = s / 4.0;
                double v = e.eval(a[0] + f * (b[0] - a[0]), a[1] + (1 - f) * (b[1] - a[1]), a[2] + f * (b[2] - a[2]));
                EXPECT_LE(r.lo, v + 1e-12 * std::fabs(v)) << text;
                EXPECT_GE(r.hi, v - 1e-12 * std::fabs(v)) << text;
            }
        }
    }
}

TEST(ExprInterval, EvenPowersAndTrigAreTight) {
    Interval r = compile("x^2").eval(Interval{-1, 2}, Interval{0}, Interval{0});
    EXPECT_EQ(r.lo, 0);
    EXPECT_GE(r.hi, 4);  // 4 moved an ulp outwards
    EXPECT_LE(r.hi, 4 * (1 + 1e-15));
    r = compile("sin(x)").eval(Interval{0, 3}, Interval{0}, Interval{0});
    EXPECT_EQ(r.hi, 1);
    EXPECT_NEAR(r.lo, 0, 1e-15);
    r = compile("cos(x)").eval(Interval{3, 3.5}, Interval{0}, Interval{0});
    EXPECT_EQ(r.lo, -1);
}

// Every operation's bounds, at point intervals, hold the exact result, for which long double
// (11 more bits, and its own libm) stands in: round-to-nearest bounds without the outward step
// miss it in about half the cases.
TEST(IntervalRounding, PointIntervalsHoldTheLongDoubleResult) {
    std::mt19937 rng(4);
    std::uniform_real_distribution<double> u(-3, 3);
    const auto holds = [](const Interval& r, long double exact) { return r.lo <= exact && exact <= r.hi; };
    int missed = 0, cases = 0;
    for (int trial = 0; trial < 20000; ++trial) {
        const double x = u(rng), y = u(rng), p = std::fabs(x) + 0.1;
        const long double lx = x, ly = y, lp = p;
        const Interval X{x}, Y{y}, P{p};
        const std::pair<Interval, long double> results[] = {
            {X + Y, lx + ly},           {X - Y, lx - ly},          {X * Y, lx * ly},        {X / P, lx / lp},
            {square(X), lx * lx},        {powInt(X, 5), lx * lx * lx * lx * lx},             {exp(X), std::exp(lx)},
            {log(P), std::log(lp)},      {sqrt(P), std::sqrt(lp)}, {sin(X), std::sin(lx)},  {cos(X), std::cos(lx)},
            {tan(X / Interval{4.0}), std::tan(lx / 4)},            {pow(P, Y), std::pow(lp, ly)},
        };
        for (const auto& [r, exact] : results) {
            ++cases;
            missed += !holds(r, exact);
        }
    }
    EXPECT_EQ(missed, 0) << "of " << cases;
}

// The largest error of glibc's double exp, log, sin, cos, tan and pow, in ulps of the result,
// against long double: the interval bounds move libmUlps outwards, which must be more.
TEST(IntervalRounding, LibmErrorsAreWithinTheWidening) {
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(-20, 20);
    double worst = 0;
    const auto ulps = [&](double computed, long double exact) {
        const double ulp = std::nextafter(std::fabs(static_cast<double>(exact)), INFINITY) - std::fabs(static_cast<double>(exact));
        worst = std::max(worst, static_cast<double>(std::fabs(computed - exact) / ulp));
    };
    for (int trial = 0; trial < 100000; ++trial) {
        const double x = u(rng), p = std::fabs(x) + 1e-3;
        ulps(std::exp(x), std::exp(static_cast<long double>(x)));
        ulps(std::log(p), std::log(static_cast<long double>(p)));
        ulps(std::sin(x), std::sin(static_cast<long double>(x)));
        ulps(std::cos(x), std::cos(static_cast<long double>(x)));
        ulps(std::tan(x), std::tan(static_cast<long double>(x)));
        ulps(std::pow(p, x / 4), std::pow(static_cast<long double>(p), static_cast<long double>(x / 4)));
    }
    RecordProperty("worstUlps", std::to_string(worst));
    EXPECT_LT(worst, libmUlps / 2);
}

TEST(ExprDual, GradientsAgreeWithFiniteDifferences) {
    const char* functions[] = {
        "(x^2 + y^2 + z^2 + 0.8)^2 - 4*(x^2 + y^2)", "sin(3*x) * cos(2*y) - z*exp(x*y)", "sqrt(x^2 + 1) / (y - 5)",
        "pow(z + 3, x) - tan(y) + log(2 + x*z)", "(x + 2)^-2 + abs(y - 2) * max(x + 3, z)",
    };
    std::mt19937 rng(2);
    std::uniform_real_distribution<double> u(-0.9, 0.9);
    for (const char* text : functions) {
        Expression e = compile(text);
        for (int trial = 0; trial < 50; ++trial) {
            const double p[3] = {u(rng), u(rng), u(rng)};
            using D = Dual<double, 3>;
            D g = e.eval(D{p[0], {1, 0, 0}}, D{p[1], {0, 1, 0}}, D{p[2], {0, 0, 1}});
            EXPECT_DOUBLE_EQ(g.v, e.eval(p[0], p[1], p[2]));
            for (int k = 0; k < 3; ++k) {
                const double h = 1e-6;
                double q0[3] = {p[0], p[1], p[2]}, q1[3] = {p[0], p[1], p[2]};
                q0[k] -= h;
                q1[k] += h;
                const double fd = (e.eval(q1[0], q1[1], q1[2]) - e.eval(q0[0], q0[1], q0[2])) / (2 * h);
                EXPECT_NEAR(g.d[k], fd, 1e-6 * (1 + std::fabs(fd))) << text << " d/d" << "xyz"[k];
            }
        }
    }
}

TEST(ExprErrors, ReportTheColumnInsideTheString) {
    // `here` puts the string's first character at column 20.
    EXPECT_EQ(errorOf("x^2 + radius"), "t.scene:3:26: in Function: unknown name 'radius' (known names: x, y, z, pi, "
                                       "sin, cos, tan, exp, log, sqrt, abs, min, max, pow)");
    EXPECT_EQ(errorOf("sinn(x)"), "t.scene:3:20: in Function: unknown name 'sinn'; did you mean 'sin'?");
    EXPECT_EQ(errorOf("(x + 1"), "t.scene:3:20: in Function: unbalanced parentheses: this '(' has no matching ')'");
    EXPECT_EQ(errorOf("x + 1)"), "t.scene:3:25: in Function: unbalanced parentheses: this ')' has no matching '('");
    EXPECT_EQ(errorOf("max(x)"), "t.scene:3:20: in Function: 'max' takes 2 arguments, found 1");
    EXPECT_EQ(errorOf("1 + sin(x, y)"), "t.scene:3:24: in Function: 'sin' takes 1 argument, found 2");
    EXPECT_EQ(errorOf("x +"), "t.scene:3:23: in Function: expected a number, a variable, a function or '(', found the end of the function");
    EXPECT_EQ(errorOf("x y"), "t.scene:3:22: in Function: expected an operator or the end of the function, found 'y'");
    EXPECT_EQ(errorOf("x $ 2"), "t.scene:3:22: in Function: unexpected character '$'");
    EXPECT_EQ(errorOf("é + x ~"), "t.scene:3:20: in Function: unexpected character 'é'");
    EXPECT_EQ(errorOf("x + sin"), "t.scene:3:24: in Function: 'sin' is a function: write sin(...)");
    EXPECT_EQ(errorOf("x(2)"), "t.scene:3:20: in Function: 'x' is not a function");
    EXPECT_EQ(errorOf(""), "t.scene:3:20: in Function: the function is empty");
    EXPECT_EQ(errorOf("1e"), "t.scene:3:21: in Function: expected digits after the exponent's 'e'");
}

}  // namespace
}  // namespace raycast
