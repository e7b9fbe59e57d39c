// The expression compiler of Implicit functions on arbitrary text, then every evaluator
// (double, interval, dual) at a few points and boxes.
#include <cstdint>
#include <string>

#include "core/error.h"
#include "geometry/dual.h"
#include "geometry/expr.h"
#include "geometry/interval.h"
#include "geometry/implicit.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace raycast;
    const std::string text(reinterpret_cast<const char*>(data), size);
    Expression f;
    try {
        f = compileExpression(text, SourceLocation{"fuzz.scene", 1, 12});
    } catch (const Error&) {
        return 0;
    }
    volatile double sink = 0;
    for (double p : {0.0, 1.0, -2.5, 1e-300, 1e300}) {
        sink = sink + f.eval(p, -p, 0.5 * p);
        const Interval box = f.eval(Interval(p - 1, p + 1), Interval(-p, 1 - p), Interval(0, 0));
        sink = sink + box.lo + box.hi;
        sink = sink + gradient(f, Vec3{p, 0.25, -p}).x;
    }
    return 0;
}
