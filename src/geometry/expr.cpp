// Recursive-descent parser for the grammar of expr.h, emitting postfix code as it goes and
// folding constants on the fly: an operator whose operands are the last one or two emitted
// instructions, both constants, is evaluated at once (an operand that ends in a constant is
// that constant, since every longer postfix operand ends in an operator).
#include "geometry/expr.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <numbers>
#include <string>

#include <fmt/format.h>

#include "core/suggest.h"

namespace raycast {
namespace {

struct Function {
    std::string_view name;
    Op               op;
    int              arity;
};
constexpr Function functions[] = {
    {"sin", Op::Sin, 1},  {"cos", Op::Cos, 1},   {"tan", Op::Tan, 1},   {"exp", Op::Exp, 1},
    {"log", Op::Log, 1},  {"sqrt", Op::Sqrt, 1}, {"abs", Op::Abs, 1},   {"min", Op::Min, 2},
    {"max", Op::Max, 2},  {"pow", Op::Pow, 2},
};
constexpr std::string_view variables[] = {"x", "y", "z", "pi"};

// Integer exponents up to this size become PowInt (exact for negative bases, tight bounds).
constexpr double maxIntPower = 64;

enum class Tok { Number, Name, Plus, Minus, Star, Slash, Caret, LParen, RParen, Comma, End };

struct Token {
    Tok              kind;
    std::string_view text;
    double           number = 0;
    std::size_t      offset = 0;  // byte offset in the function's text
};

std::string describe(const Token& t) {
    if (t.kind == Tok::End) return "the end of the function";
    return fmt::format("'{}'", t.text);
}

class Parser {
public:
    Parser(std::string_view text, const SourceLocation& start) : text_(text), start_(start) {
        if (text.size() > Expression::maxLength)
            fail(0, fmt::format("the function is longer than the limit of {} characters", Expression::maxLength));
        tokenize();
    }

    Expression run() {
        if (tokens_.front().kind == Tok::End) fail(0, "the function is empty");
        sum();
        const Token& t = peek();
        if (t.kind == Tok::RParen) fail(t.offset, "unbalanced parentheses: this ')' has no matching '('");
        if (t.kind != Tok::End)
            fail(t.offset, fmt::format("expected an operator or the end of the function, found {}", describe(t)));
        return std::move(expr_);
    }

private:
    // The scene file's column of byte `offset`: the string's columns count code points, as the
    // scene lexer's do, so continuation bytes of UTF-8 are not counted.
    [[noreturn]] void fail(std::size_t offset, const std::string& message) const {
        int column = start_.column;
        for (std::size_t i = 0; i < offset && i < text_.size(); ++i)
            if ((static_cast<unsigned char>(text_[i]) & 0xC0) != 0x80) ++column;
        throw Error(SourceLocation{start_.file, start_.line, column}, fmt::format("in Function: {}", message));
    }

    void tokenize() {
        std::size_t i = 0;
        while (i < text_.size()) {
            const char c = text_[i];
            if (c == ' ' || c == '\t') { ++i; continue; }
            Token t{Tok::End, text_.substr(i, 1), 0, i};
            if ((c >= '0' && c <= '9') || c == '.') {
                i = number(t);
            } else if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') {
                std::size_t j = i;
                while (j < text_.size() && (std::isalnum(static_cast<unsigned char>(text_[j])) || text_[j] == '_')) ++j;
                t.kind = Tok::Name;
                t.text = text_.substr(i, j - i);
                i = j;
            } else {
                switch (c) {
                    case '+': t.kind = Tok::Plus; break;
                    case '-': t.kind = Tok::Minus; break;
                    case '*': t.kind = Tok::Star; break;
                    case '/': t.kind = Tok::Slash; break;
                    case '^': t.kind = Tok::Caret; break;
                    case '(': t.kind = Tok::LParen; break;
                    case ')': t.kind = Tok::RParen; break;
                    case ',': t.kind = Tok::Comma; break;
                    default: {
                        std::size_t len = 1;  // the whole UTF-8 sequence, for the message
                        while (i + len < text_.size() && (static_cast<unsigned char>(text_[i + len]) & 0xC0) == 0x80) ++len;
                        fail(i, fmt::format("unexpected character '{}'", text_.substr(i, len)));
                    }
                }
                ++i;
            }
            tokens_.push_back(t);
        }
        tokens_.push_back(Token{Tok::End, {}, 0, text_.size()});
    }

    // digits [. digits] [(e|E) [+-] digits], or . digits
    std::size_t number(Token& t) {
        std::size_t i = t.offset, j = i;
        auto digits = [&] {
            std::size_t k = j;
            while (j < text_.size() && std::isdigit(static_cast<unsigned char>(text_[j]))) ++j;
            return j > k;
        };
        bool any = digits();
        if (j < text_.size() && text_[j] == '.') {
            ++j;
            any |= digits();
        }
        if (!any) fail(i, "expected a digit before or after '.'");
        if (j < text_.size() && (text_[j] == 'e' || text_[j] == 'E')) {
            std::size_t e = j++;
            if (j < text_.size() && (text_[j] == '+' || text_[j] == '-')) ++j;
            if (!digits()) fail(e, "expected digits after the exponent's 'e'");
        }
        t.kind = Tok::Number;
        t.text = text_.substr(i, j - i);
        auto [end, ec] = std::from_chars(t.text.data(), t.text.data() + t.text.size(), t.number);
        if (ec != std::errc{} || !std::isfinite(t.number)) fail(i, fmt::format("number '{}' is out of range", t.text));
        return j;
    }

    const Token& peek() const { return tokens_[pos_]; }
    const Token& next() { return tokens_[pos_++]; }

    void emit(Instruction in, int stackEffect) {
        expr_.code.push_back(in);
        depth_ += stackEffect;
        if (depth_ > Expression::maxStack) fail(peek().offset, "the function is nested too deeply");
        expr_.stackSize = std::max(expr_.stackSize, depth_);
    }
    bool lastIsConst(int k) const {  // the last k instructions are all constants
        const auto& code = expr_.code;
        if (static_cast<int>(code.size()) < k) return false;
        for (int i = 1; i <= k; ++i)
            if (code[code.size() - i].op != Op::Const) return false;
        return true;
    }

    void unaryOp(Op op, int n = 0) {
        if (lastIsConst(1)) {
            Instruction& c = expr_.code.back();
            Expression e{{{Op::Const, 0, c.c}, {op, n, 0}}, 1};
            c.c = e.eval(0.0, 0.0, 0.0);
            return;
        }
        emit({op, n, 0}, 0);
    }
    void binaryOp(Op op) {
        auto& code = expr_.code;
        if (lastIsConst(2)) {
            const double a = code[code.size() - 2].c, b = code.back().c;
            code.pop_back();
            --depth_;
            Expression e{{{Op::Const, 0, a}, {Op::Const, 0, b}, {op, 0, 0}}, 2};
            code.back().c = e.eval(0.0, 0.0, 0.0);
            return;
        }
        // A constant integer exponent: x^2 -> Square, x^n -> PowInt.
        if (op == Op::Pow && lastIsConst(1)) {
            const double n = code.back().c;
            if (n == std::round(n) && std::fabs(n) <= maxIntPower) {
                code.pop_back();
                --depth_;
                if (n == 1) return;
                unaryOp(n == 2 ? Op::Square : Op::PowInt, static_cast<int>(n));
                return;
            }
        }
        emit({op, 0, 0}, -1);
    }

    void sum() {
        product();
        while (peek().kind == Tok::Plus || peek().kind == Tok::Minus) {
            const Op op = next().kind == Tok::Plus ? Op::Add : Op::Sub;
            product();
            binaryOp(op);
        }
    }
    void product() {
        unary();
        while (peek().kind == Tok::Star || peek().kind == Tok::Slash) {
            const Op op = next().kind == Tok::Star ? Op::Mul : Op::Div;
            unary();
            binaryOp(op);
        }
    }
    // Every nested construct passes through here, so counting here bounds the recursion.
    void unary() {
        struct Nesting {
            int& depth;
            explicit Nesting(int& d) : depth(++d) {}
            ~Nesting() { --depth; }
        } nesting(nesting_);
        if (nesting_ > Expression::maxNesting + 1)  // the function itself is the first level
            fail(peek().offset, fmt::format("the function is nested more than {} deep", Expression::maxNesting));
        if (peek().kind == Tok::Minus) {
            next();
            unary();
            unaryOp(Op::Neg);
        } else if (peek().kind == Tok::Plus) {
            next();
            unary();
        } else {
            power();
        }
    }
    void power() {
        primary();
        if (peek().kind == Tok::Caret) {
            next();
            unary();
            binaryOp(Op::Pow);
        }
    }

    void primary() {
        const Token& t = next();
        switch (t.kind) {
            case Tok::Number: emit({Op::Const, 0, t.number}, 1); return;
            case Tok::Name: name(t); return;
            case Tok::LParen: {
                sum();
                const Token& close = next();
                if (close.kind != Tok::RParen) closeExpected(t, close);
                return;
            }
            default: fail(t.offset, fmt::format("expected a number, a variable, a function or '(', found {}", describe(t)));
        }
    }

    [[noreturn]] void closeExpected(const Token& open, const Token& found) const {
        if (found.kind == Tok::End)
            fail(open.offset, "unbalanced parentheses: this '(' has no matching ')'");
        fail(found.offset, fmt::format("expected ')' to close the '(' at column {}, found {}",
                                       start_.column + static_cast<int>(open.offset), describe(found)));
    }

    void name(const Token& t) {
        const bool call = peek().kind == Tok::LParen;
        if (t.text == "x" || t.text == "y" || t.text == "z" || t.text == "pi") {
            if (call) fail(t.offset, fmt::format("'{}' is not a function", t.text));
            if (t.text == "pi") emit({Op::Const, 0, std::numbers::pi}, 1);
            else emit({t.text == "x" ? Op::X : t.text == "y" ? Op::Y : Op::Z, 0, 0}, 1);
            return;
        }
        for (const Function& f : functions) {
            if (f.name != t.text) continue;
            if (!call) fail(t.offset, fmt::format("'{}' is a function: write {}(...)", f.name, f.name));
            const Token& open = next();
            int count = 0;
            if (peek().kind != Tok::RParen) {
                while (true) {
                    sum();
                    ++count;
                    if (peek().kind != Tok::Comma) break;
                    next();
                }
            }
            const Token& close = next();
            if (close.kind != Tok::RParen) closeExpected(open, close);
            if (count != f.arity)
                fail(t.offset, fmt::format("'{}' takes {} argument{}, found {}", f.name, f.arity, f.arity == 1 ? "" : "s", count));
            if (f.arity == 1) unaryOp(f.op);
            else binaryOp(f.op);
            return;
        }
        std::vector<std::string_view> known(std::begin(variables), std::end(variables));
        for (const Function& f : functions) known.push_back(f.name);
        std::string hint = didYouMean(t.text, known);
        if (hint.empty()) hint = fmt::format(" (known names: {})", fmt::join(known, ", "));
        fail(t.offset, fmt::format("unknown name '{}'{}", t.text, hint));
    }

    std::string_view   text_;
    SourceLocation     start_;
    std::vector<Token> tokens_;
    std::size_t        pos_ = 0;
    Expression         expr_;
    int                depth_ = 0;
    int                nesting_ = 0;  // unary() calls in progress
};

}  // namespace

Expression compileExpression(std::string_view text, const SourceLocation& start) { return Parser(text, start).run(); }

}  // namespace raycast
