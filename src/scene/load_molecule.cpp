// XYZ: the atom count, a comment line, then one `Element x y z` line per atom (the element may
// be an atomic number; further columns are ignored); only the first frame of a multi-frame
// file is read. PDB: ATOM and HETATM records of the first model, coordinates in columns 31-54
// and the element in columns 77-78, or, where those are blank, from the atom name in columns
// 13-16 (wwPDB format 3.3, "Coordinate Section").
#include "scene/load_molecule.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>

#include <fmt/format.h>

#include "core/error.h"
#include "scene/limits.h"
#include "scene/read_file.h"

namespace raycast {
namespace {

struct Line {
    std::string_view text;
    int              number;  // 1-based
};

std::vector<Line> splitLines(std::string_view text) {
    std::vector<Line> lines;
    int number = 1;
    while (!text.empty()) {
        std::size_t end = text.find('\n');
        std::string_view line = text.substr(0, end);
        if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
        lines.push_back({line, number++});
        if (end == std::string_view::npos) break;
        text.remove_prefix(end + 1);
    }
    return lines;
}

struct Field {
    std::string_view text;
    int              column;  // 1-based
};

std::vector<Field> splitFields(std::string_view line) {
    std::vector<Field> fields;
    std::size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i]))) ++i;
        std::size_t j = i;
        while (j < line.size() && !std::isspace(static_cast<unsigned char>(line[j]))) ++j;
        if (j > i) fields.push_back({line.substr(i, j - i), static_cast<int>(i) + 1});
        i = j;
    }
    return fields;
}

std::string_view trim(std::string_view s) {
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
    return s;
}

bool parseNumber(std::string_view s, double& value) {
    if (!s.empty() && s.front() == '+') s.remove_prefix(1);
    auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
    return ec == std::errc{} && end == s.data() + s.size() && std::isfinite(value);
}

[[noreturn]] void fail(const std::string& file, int line, int column, const std::string& message) {
    throw Error(SourceLocation{file, line, column}, message);
}

const Element& element(std::string_view name, const std::string& file, int line, int column) {
    int number = 0;
    auto [end, ec] = std::from_chars(name.data(), name.data() + name.size(), number);
    const Element* e = ec == std::errc{} && end == name.data() + name.size() ? findElement(number) : findElement(name);
    if (!e) fail(file, line, column, fmt::format("unknown element '{}'", name));
    return *e;
}

}  // namespace

std::vector<MoleculeAtom> parseXyz(std::string_view text, const std::string& file) {
    const std::vector<Line> lines = splitLines(text);
    if (lines.empty() || trim(lines[0].text).empty()) fail(file, 1, 1, "expected the number of atoms on the first line");
    const std::vector<Field> head = splitFields(lines[0].text);
    long count = 0;
    auto [end, ec] = std::from_chars(head[0].text.data(), head[0].text.data() + head[0].text.size(), count);
    if (ec != std::errc{} || end != head[0].text.data() + head[0].text.size() || count < 0)
        fail(file, 1, head[0].column, fmt::format("expected the number of atoms, found '{}'", head[0].text));
    if (count == 0) fail(file, 1, head[0].column, "the file has no atoms");
    std::vector<MoleculeAtom> atoms;
    for (long k = 0; k < count; ++k) {
        const std::size_t index = 2 + static_cast<std::size_t>(k);
        if (index >= lines.size() || trim(lines[index].text).empty()) {
            const int at = index < lines.size() ? lines[index].number : static_cast<int>(lines.size()) + 1;
            fail(file, at, 1, fmt::format("expected atom {} of {} ('Element x y z'), found {}", k + 1, count,
                                          index < lines.size() ? "an empty line" : "the end of the file"));
        }
        const Line& line = lines[index];
        const std::vector<Field> f = splitFields(line.text);
        const Element& e = element(f[0].text, file, line.number, f[0].column);
        Vec3 p;
        for (int axis = 0; axis < 3; ++axis) {
            const std::size_t i = 1 + static_cast<std::size_t>(axis);
            if (i >= f.size())
                fail(file, line.number, static_cast<int>(line.text.size()) + 1,
                     fmt::format("expected the {} coordinate after '{}'", "xyz"[axis], f[0].text));
            if (!parseNumber(f[i].text, p[axis]))
                fail(file, line.number, f[i].column,
                     fmt::format("expected the {} coordinate (a number), found '{}'", "xyz"[axis], f[i].text));
        }
        atoms.push_back({&e, p});
    }
    return atoms;
}

std::vector<MoleculeAtom> parsePdb(std::string_view text, const std::string& file) {
    std::vector<MoleculeAtom> atoms;
    for (const Line& line : splitLines(text)) {
        const std::string_view record = line.text.substr(0, 6);
        if (record == "ENDMDL" || trim(record) == "END") break;  // the first model only
        if (record != "ATOM  " && record != "HETATM") continue;
        if (line.text.size() < 54)
            fail(file, line.number, static_cast<int>(line.text.size()) + 1,
                 fmt::format("{} record ends at column {}; its coordinates need columns 31-54", trim(record),
                             line.text.size()));
        Vec3 p;
        for (int axis = 0; axis < 3; ++axis) {
            const int column = 31 + 8 * axis;
            const std::string_view field = trim(line.text.substr(column - 1, 8));
            if (!parseNumber(field, p[axis]))
                fail(file, line.number, column,
                     fmt::format("expected the {} coordinate (a number in columns {}-{}), found '{}'", "xyz"[axis],
                                 column, column + 7, field));
        }
        // The element: columns 77-78, else the atom name (columns 13-16), whose first column is
        // blank for one-letter elements (" CA " is an alpha carbon, "CA  " calcium).
        std::string_view symbol = line.text.size() >= 77 ? trim(line.text.substr(76, 2)) : std::string_view{};
        int column = 77;
        if (symbol.empty()) {
            const std::string_view name = line.text.substr(12, 4);
            column = 13;
            std::size_t i = 0;
            if (name[0] == ' ' || std::isdigit(static_cast<unsigned char>(name[0]))) {
                i = 1;
                column = 14;
            }
            std::size_t n = 0;
            while (i + n < name.size() && std::isalpha(static_cast<unsigned char>(name[i + n])) && n < (i == 0 ? 2u : 1u)) ++n;
            symbol = name.substr(i, n);
            if (symbol.empty()) fail(file, line.number, 13, fmt::format("no element in columns 77-78 or in the atom name '{}'", name));
        }
        atoms.push_back({&element(symbol, file, line.number, column), p});
    }
    if (atoms.empty()) fail(file, 0, 0, "the file has no ATOM or HETATM records");
    return atoms;
}

std::vector<MoleculeAtom> loadMolecule(const std::string& path, const std::string& shownName) {
    std::string extension = std::filesystem::path(path).extension().string();
    for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (extension != ".xyz" && extension != ".pdb")
        throw Error(SourceLocation{shownName, 0, 0}, fmt::format("unknown molecule file type '{}' (expected .xyz or .pdb)", extension));
    // The limits of scene/limits.h (docs/limits.md): the size while reading, the atoms after.
    FileBytes file = readFile(path, maxMoleculeFileBytes);
    if (file.problem == FileBytes::Problem::TooLarge)
        throw Error(SourceLocation{shownName, 0, 0},
                    fmt::format("molecule file is larger than the limit of {} MiB", maxMoleculeFileBytes >> 20));
    if (file.problem != FileBytes::Problem::None)
        throw Error(SourceLocation{shownName, 0, 0}, fmt::format("cannot open molecule file '{}'", shownName));
    std::vector<MoleculeAtom> atoms = extension == ".xyz" ? parseXyz(file.bytes, shownName) : parsePdb(file.bytes, shownName);
    if (atoms.size() > maxAtoms)
        throw Error(SourceLocation{shownName, 0, 0},
                    fmt::format("molecule file has {} atoms, more than the limit of {}", atoms.size(), maxAtoms));
    return atoms;
}

BlobTerm atomTerm(const MoleculeAtom& atom, double threshold) {
    const double sigma = atom.element->vdwRadius / std::sqrt(2 * std::log(1 / threshold));
    return BlobTerm{atom.position, {sigma, sigma, sigma}, 1.0, atom.element->cpk};
}

}  // namespace raycast
