// XYZ: the atom count, a comment line, then one `Element x y z` line per atom (the element may
// be an atomic number; further columns are ignored); only the first frame of a multi-frame
// file is read. XYZ is parsed here: gemmi, which reads PDB and mmCIF (load_structure.cpp), does
// not read it, and Open Babel, which does, is a large GPL library for a format this small.
// Reading the file, gzip included, and the atom selection are here too.
#include "scene/load_molecule.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <memory>

#include <zlib.h>

#include <fmt/format.h>

#include "core/error.h"
#include "scene/limits.h"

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

MoleculeFormat moleculeFormat(const std::string& path, const std::string& shownName) {
    std::string name = std::filesystem::path(path).filename().string();
    for (char& c : name) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (name.ends_with(".gz")) name.resize(name.size() - 3);
    const std::string extension = std::filesystem::path(name).extension().string();
    if (extension == ".xyz") return MoleculeFormat::Xyz;
    if (extension == ".pdb" || extension == ".ent") return MoleculeFormat::Pdb;
    if (extension == ".cif" || extension == ".mmcif") return MoleculeFormat::Mmcif;
    throw Error(SourceLocation{shownName, 0, 0},
                fmt::format("unknown molecule file type '{}' (expected .xyz, .pdb, .ent, .cif or .mmcif, each "
                            "optionally .gz)",
                            extension));
}

Molecule parseStructure(std::string_view text, MoleculeFormat format, const std::string& fileName) {
    Molecule molecule;
    molecule.hasResidues = true;
    for (const StructureAtom& a : readStructure(text, format, fileName, [](int z) { return findElement(z) != nullptr; }))
        molecule.atoms.push_back({findElement(a.element), {a.x, a.y, a.z}, a.chain, a.residue, a.water});
    return molecule;
}

Molecule parseMolecule(std::string_view text, MoleculeFormat format, const std::string& fileName) {
    if (format == MoleculeFormat::Xyz) return Molecule{parseXyz(text, fileName), false};
    return parseStructure(text, format, fileName);
}

namespace {

// zlib's reason for the last failure on `file`, "" if none; its "PATH: " prefix taken off.
std::string gzipError(gzFile file, const std::string& path) {
    int code = Z_OK;
    std::string message = gzerror(file, &code);
    if (code == Z_OK || code == Z_STREAM_END) return {};
    if (message.starts_with(path + ": ")) message.erase(0, path.size() + 2);
    return message;
}

// The file's bytes, gunzipped where it is gzip (zlib's gzread passes other files through as they
// are), at most maxMoleculeFileBytes of them either way (docs/limits.md): a small .gz cannot
// inflate past the limit.
std::string readMoleculeFile(const std::string& path, const std::string& shownName) {
    auto fail = [&](const std::string& message) { throw Error(SourceLocation{shownName, 0, 0}, message); };
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) fail(fmt::format("cannot open molecule file '{}': it is a folder", shownName));
    if (const std::uintmax_t bytes = std::filesystem::file_size(path, ec); !ec && bytes > maxMoleculeFileBytes)
        fail(fmt::format("molecule file is larger than the limit of {} MiB", maxMoleculeFileBytes >> 20));
    const std::unique_ptr<gzFile_s, int (*)(gzFile)> file(gzopen(path.c_str(), "rb"), &gzclose);
    if (!file) fail(fmt::format("cannot open molecule file '{}'", shownName));
    std::string text;
    char buffer[1 << 16];
    for (;;) {
        const int count = gzread(file.get(), buffer, sizeof buffer);
        if (count < 0) fail(fmt::format("cannot read molecule file '{}': {}", shownName, gzipError(file.get(), path)));
        if (count == 0) break;
        if (text.size() + static_cast<std::size_t>(count) > maxMoleculeFileBytes)
            fail(fmt::format("molecule file is larger than the limit of {} MiB (uncompressed)", maxMoleculeFileBytes >> 20));
        text.append(buffer, static_cast<std::size_t>(count));
    }
    // A gzip stream cut short reads as far as it goes without an error from gzread.
    if (const std::string error = gzipError(file.get(), path); !error.empty())
        fail(fmt::format("cannot read molecule file '{}': {}", shownName, error));
    return text;
}

}  // namespace

Molecule loadMolecule(const std::string& path, const std::string& shownName, const MoleculeSelection& selection) {
    const MoleculeFormat format = moleculeFormat(path, shownName);
    Molecule molecule = parseMolecule(readMoleculeFile(path, shownName), format, shownName);
    std::erase_if(molecule.atoms, [&](const MoleculeAtom& atom) {
        return (!selection.waters && atom.water) || (!selection.hydrogens && atom.element->number == 1);
    });
    if (molecule.atoms.empty())
        throw Error(SourceLocation{shownName, 0, 0}, "no atoms are left once waters and hydrogens are left out");
    if (molecule.atoms.size() > maxAtoms)
        throw Error(SourceLocation{shownName, 0, 0},
                    fmt::format("molecule file has {} atoms, more than the limit of {}", molecule.atoms.size(), maxAtoms));
    return molecule;
}

BlobTerm atomTerm(const MoleculeAtom& atom, double threshold, AtomColouring colouring) {
    const double sigma = atom.element->vdwRadius / std::sqrt(2 * std::log(1 / threshold));
    BlobTerm term{atom.position, {sigma, sigma, sigma}, 1.0};
    switch (colouring) {
        case AtomColouring::Material: break;
        case AtomColouring::ByElement: term.colour = atom.element->cpk; break;
        case AtomColouring::ByChain: term.colour = vmdColour(atom.chain); break;
        case AtomColouring::ByResidue: term.colour = vmdColour(atom.residue); break;
    }
    return term;
}

}  // namespace raycast
