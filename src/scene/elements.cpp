// The element table of molecule files: van der Waals radii from Bondi (1964, "van der Waals
// Volumes and Radii", J. Phys. Chem. 68, 441; H = 1.20 A) where Bondi gives one, else from
// Mantina et al. (2009, "Consistent van der Waals Radii for the Whole Main Group", J. Phys.
// Chem. A 113, 5806), and 2.00 A for the transition metals neither lists (the default of Jmol
// and PyMOL). CPK colours are Jmol's (jmol.sourceforge.net/jscolors), given as sRGB hex and
// decoded to the renderer's linear RGB.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/srgb_curve.h"
#include "scene/load_molecule.h"

namespace raycast {
namespace {

struct Row {
    const char*   symbol;
    int           number;
    double        radius;
    std::uint32_t srgb;  // 0xRRGGBB
};

constexpr Row rows[] = {
    {"H", 1, 1.20, 0xFFFFFF},  {"He", 2, 1.40, 0xD9FFFF}, {"Li", 3, 1.82, 0xCC80FF}, {"Be", 4, 1.53, 0xC2FF00},
    {"B", 5, 1.92, 0xFFB5B5},  {"C", 6, 1.70, 0x909090},  {"N", 7, 1.55, 0x3050F8},  {"O", 8, 1.52, 0xFF0D0D},
    {"F", 9, 1.47, 0x90E050},  {"Ne", 10, 1.54, 0xB3E3F5}, {"Na", 11, 2.27, 0xAB5CF2}, {"Mg", 12, 1.73, 0x8AFF00},
    {"Al", 13, 1.84, 0xBFA6A6}, {"Si", 14, 2.10, 0xF0C8A0}, {"P", 15, 1.80, 0xFF8000}, {"S", 16, 1.80, 0xFFFF30},
    {"Cl", 17, 1.75, 0x1FF01F}, {"Ar", 18, 1.88, 0x80D1E3}, {"K", 19, 2.75, 0x8F40D4}, {"Ca", 20, 2.31, 0x3DFF00},
    {"Ti", 22, 2.00, 0xBFC2C7}, {"Cr", 24, 2.00, 0x8A99C7}, {"Mn", 25, 2.00, 0x9C7AC7}, {"Fe", 26, 2.00, 0xE06633},
    {"Co", 27, 2.00, 0xF090A0}, {"Ni", 28, 1.63, 0x50D050}, {"Cu", 29, 1.40, 0xC88033}, {"Zn", 30, 1.39, 0x7D80B0},
    {"Ga", 31, 1.87, 0xC28F8F}, {"Ge", 32, 2.11, 0x668F8F}, {"As", 33, 1.85, 0xBD80E3}, {"Se", 34, 1.90, 0xFFA100},
    {"Br", 35, 1.85, 0xA62929}, {"Kr", 36, 2.02, 0x5CB8D1}, {"Rb", 37, 3.03, 0x702EB0}, {"Sr", 38, 2.49, 0x00FF00},
    {"Pd", 46, 1.63, 0x006985}, {"Ag", 47, 1.72, 0xC0C0C0}, {"Cd", 48, 1.58, 0xFFD98F}, {"In", 49, 1.93, 0xA67573},
    {"Sn", 50, 2.17, 0x668080}, {"Sb", 51, 2.06, 0x9E63B5}, {"Te", 52, 2.06, 0xD47A00}, {"I", 53, 1.98, 0x940094},
    {"Xe", 54, 2.16, 0x429EB0}, {"Cs", 55, 3.43, 0x57178F}, {"Ba", 56, 2.68, 0x00C900}, {"Pt", 78, 1.75, 0xD0D0E0},
    {"Au", 79, 1.66, 0xFFD123}, {"Hg", 80, 1.55, 0xB8B8D0}, {"Tl", 81, 1.96, 0xA6544D}, {"Pb", 82, 2.02, 0x575961},
    {"Bi", 83, 2.07, 0x9E4FB5}, {"U", 92, 1.86, 0x008FFF},
};

const std::vector<Element>& table() {
    static const std::vector<Element> elements = [] {
        std::vector<Element> e;
        for (const Row& r : rows) {
            auto channel = [&](int shift) { return linearFromSrgb(((r.srgb >> shift) & 0xFF) / 255.0); };
            e.push_back({r.symbol, r.number, r.radius, {channel(16), channel(8), channel(0)}});
        }
        return e;
    }();
    return elements;
}

}  // namespace

const Element* findElement(std::string_view symbol) {
    for (const Element& e : table()) {
        if (e.symbol.size() != symbol.size()) continue;
        if (std::equal(symbol.begin(), symbol.end(), e.symbol.begin(),
                       [](char a, char b) { return std::tolower(static_cast<unsigned char>(a)) == std::tolower(static_cast<unsigned char>(b)); }))
            return &e;
    }
    return nullptr;
}

const Element* findElement(int number) {
    for (const Element& e : table())
        if (e.number == number) return &e;
    return nullptr;
}

}  // namespace raycast
