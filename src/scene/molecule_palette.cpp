// VMD's colour table for `Colour = ByChain` and `ByResidue` (VMD 1.9, Scene.C's defaultColor;
// Humphrey, Dalke and Schulten 1996, "VMD: Visual Molecular Dynamics"). VMD gives the k-th name
// of a colour category it meets (a chain, a residue name) colour id k mod 32, its count of
// visible colours (MoleculeList.C, add_color_names); a file's own order of first appearance
// stands in for VMD's session-wide one. The values are display values, decoded here from sRGB.
#include "core/srgb_curve.h"
#include "scene/load_molecule.h"

namespace raycast {
namespace {

constexpr double vmdTable[32][3] = {
    {0.00, 0.00, 1.00}, {1.00, 0.00, 0.00}, {0.35, 0.35, 0.35}, {1.00, 0.50, 0.00},  // blue red gray orange
    {1.00, 1.00, 0.00}, {0.50, 0.50, 0.20}, {0.60, 0.60, 0.60}, {0.00, 1.00, 0.00},  // yellow tan silver green
    {1.00, 1.00, 1.00}, {1.00, 0.60, 0.60}, {0.25, 0.75, 0.75}, {0.65, 0.00, 0.65},  // white pink cyan purple
    {0.50, 0.90, 0.40}, {0.90, 0.40, 0.70}, {0.50, 0.30, 0.00}, {0.50, 0.50, 0.75},  // lime mauve ochre iceblue
    {0.00, 0.00, 0.00}, {0.88, 0.97, 0.02}, {0.55, 0.90, 0.02}, {0.00, 0.90, 0.04},  // black yellow2 yellow3 green2
    {0.00, 0.90, 0.50}, {0.00, 0.88, 1.00}, {0.00, 0.76, 1.00}, {0.02, 0.38, 0.67},  // green3 cyan2 cyan3 blue2
    {0.01, 0.04, 0.93}, {0.27, 0.00, 0.98}, {0.45, 0.00, 0.90}, {0.90, 0.00, 0.90},  // blue3 violet violet2 magenta
    {1.00, 0.00, 0.66}, {0.98, 0.00, 0.23}, {0.81, 0.00, 0.00}, {0.89, 0.35, 0.00},  // magenta2 red2 red3 orange2
};

}  // namespace

Colour vmdColour(std::uint32_t index) {
    const double* c = vmdTable[index % 32];
    return {linearFromSrgb(c[0]), linearFromSrgb(c[1]), linearFromSrgb(c[2])};
}

}  // namespace raycast
