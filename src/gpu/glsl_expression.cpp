#include "gpu/glsl_expression.h"

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include <fmt/format.h>

namespace raycast::gpu {
namespace {

// A float as a GLSL expression: a literal of nine significant digits (exact for every float), or
// the bit pattern for infinities and NaN, which GLSL has no literals for.
std::string glslFloat(float x) {
    if (std::isnan(x)) return "uintBitsToFloat(0x7fc00000u)";
    if (std::isinf(x)) return x > 0 ? "uintBitsToFloat(0x7f800000u)" : "uintBitsToFloat(0xff800000u)";
    return fmt::format("{:.9e}", x);
}

// The floats next below and above the double c (equal when c is a float).
float floatBelow(double c) {
    const float f = static_cast<float>(c);
    return static_cast<double>(f) > c ? std::nextafter(f, -std::numeric_limits<float>::infinity()) : f;
}
float floatAbove(double c) {
    const float f = static_cast<float>(c);
    return static_cast<double>(f) < c ? std::nextafter(f, std::numeric_limits<float>::infinity()) : f;
}

// One arithmetic: the prefix of its helper functions, its type, and how variables and constants
// enter it.
struct Arithmetic {
    const char* prefix;  // d (a value with derivatives: interval.glsl overloads it for vec2 and vec4), id
    const char* type;
    std::string (*constant)(double c);
    std::string (*variable)(int axis);  // 0, 1, 2 for x, y, z
};

const char* const axes[] = {"x", "y", "z"};

const Arithmetic pointAlongRay{"d", "vec2", [](double c) { return fmt::format("vec2({}, 0.0)", glslFloat(static_cast<float>(c))); },
                               [](int a) { return fmt::format("vec2(p.{0}, v.{0})", axes[a]); }};
const Arithmetic rangeAlongRay{"id", "vec4",
                               [](double c) {
                                   if (std::isnan(c)) return std::string("vec4(uintBitsToFloat(0x7fc00000u))");
                                   return fmt::format("vec4({}, {}, 0.0, 0.0)", glslFloat(floatBelow(c)), glslFloat(floatAbove(c)));
                               },
                               [](int a) { return fmt::format("vec4(lo.{0}, hi.{0}, v.{0}, v.{0})", axes[a]); }};
const Arithmetic gradient{"d", "vec4",
                          [](double c) { return fmt::format("vec4({}, 0.0, 0.0, 0.0)", glslFloat(static_cast<float>(c))); },
                          [](int a) {
                              return fmt::format("vec4(p.{}, {}, {}, {})", axes[a], a == 0 ? "1.0" : "0.0", a == 1 ? "1.0" : "0.0",
                                                 a == 2 ? "1.0" : "0.0");
                          }};

const char* opName(Op op) {
    switch (op) {
        case Op::Add: return "Add";
        case Op::Sub: return "Sub";
        case Op::Mul: return "Mul";
        case Op::Div: return "Div";
        case Op::Min: return "Min";
        case Op::Max: return "Max";
        case Op::Pow: return "Pow";
        case Op::Neg: return "Neg";
        case Op::Square: return "Square";
        case Op::PowInt: return "PowInt";
        case Op::Sin: return "Sin";
        case Op::Cos: return "Cos";
        case Op::Tan: return "Tan";
        case Op::Exp: return "Exp";
        case Op::Log: return "Log";
        case Op::Sqrt: return "Sqrt";
        case Op::Abs: return "Abs";
        case Op::Const: case Op::X: case Op::Y: case Op::Z: break;
    }
    return "";
}

// The body of one function: each instruction's result in its own temporary, the stack of the
// CPU's evaluator becoming names.
std::string body(const Expression& f, const Arithmetic& a) {
    std::string out;
    std::vector<std::string> stack;
    int next = 0;
    for (const Instruction& in : f.code) {
        std::string value;
        switch (in.op) {
            case Op::Const: value = a.constant(in.c); break;
            case Op::X: value = a.variable(0); break;
            case Op::Y: value = a.variable(1); break;
            case Op::Z: value = a.variable(2); break;
            case Op::Add: case Op::Sub: case Op::Mul: case Op::Div: case Op::Min: case Op::Max: case Op::Pow: {
                const std::string rhs = stack.back();
                stack.pop_back();
                value = fmt::format("{}{}({}, {})", a.prefix, opName(in.op), stack.back(), rhs);
                stack.pop_back();
                break;
            }
            case Op::PowInt:
                value = fmt::format("{}PowInt({}, {})", a.prefix, stack.back(), in.n);
                stack.pop_back();
                break;
            default:
                value = fmt::format("{}{}({})", a.prefix, opName(in.op), stack.back());
                stack.pop_back();
                break;
        }
        const std::string name = fmt::format("s{}", next++);
        out += fmt::format("    const {} {} = {};\n", a.type, name, value);
        stack.push_back(name);
    }
    out += fmt::format("    return {};\n", stack.back());  // the parser never gives an empty program
    return out;
}

}  // namespace

std::string expressionGlsl(const Expression& f, int k) {
    return fmt::format("vec2 implicitAt_{0}(vec3 p, vec3 v) {{\n{1}}}\n"
                       "vec4 implicitRange_{0}(vec3 lo, vec3 hi, vec3 v) {{\n{2}}}\n"
                       "vec4 implicitGradient_{0}(vec3 p) {{\n{3}}}\n",
                       k, body(f, pointAlongRay), body(f, rangeAlongRay), body(f, gradient));
}

std::string implicitFunctionsGlsl(const Scene& scene, const SceneBuffers& buffers) {
    if (buffers.implicitShapes.empty()) return {};
    std::string out = "// Generated from the scene's Implicit expressions by src/gpu/glsl_expression.cpp.\n";
    std::string at, range, grad;
    for (std::size_t k = 0; k < buffers.implicitShapes.size(); ++k) {
        out += expressionGlsl(scene.implicits[buffers.implicitShapes[k]].f, static_cast<int>(k));
        at += fmt::format("        case {0}u: return implicitAt_{0}(p, v);\n", k);
        range += fmt::format("        case {0}u: return implicitRange_{0}(lo, hi, v);\n", k);
        grad += fmt::format("        case {0}u: return implicitGradient_{0}(p);\n", k);
    }
    out += fmt::format("vec2 implicitAt(uint which, vec3 p, vec3 v) {{\n    switch (which) {{\n{}    }}\n    return vec2(0.0);\n}}\n", at);
    out += fmt::format("vec4 implicitRange(uint which, vec3 lo, vec3 hi, vec3 v) {{\n    switch (which) {{\n{}    }}\n"
                       "    return vec4(0.0);\n}}\n", range);
    out += fmt::format("vec4 implicitValueGradient(uint which, vec3 p) {{\n    switch (which) {{\n{}    }}\n    return vec4(0.0);\n}}\n",
                       grad);
    return out;
}

}  // namespace raycast::gpu
