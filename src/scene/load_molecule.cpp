// XYZ: the atom count, a comment line, then one `Element x y z` line per atom (the element may
// be an atomic number; further columns are ignored). Frames of a trajectory follow one another
// in the same form, each with the first frame's number of atoms (as VMD's xyzplugin reads them);
// blank lines may end the file. XYZ is parsed here: gemmi, which reads PDB and mmCIF
// (load_structure.cpp), does not read it, and Open Babel, which does, is a large GPL library for a format this small.
// Reading the file, gzip included, and the atom selection are here too.
#include "scene/load_molecule.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <memory>

#include <zlib.h>

#include <fmt/format.h>

#include "core/error.h"
#include "scene/limits.h"
#include "scene/memory_budget.h"

namespace raycast {
namespace {

struct Line {
    std::string_view text;
    int              number;  // 1-based
};

// The lines of a text one at a time, without a table of them: an XYZ file of ten million atoms
// has as many lines.
class Lines {
public:
    explicit Lines(std::string_view text) : rest_(text) {}

    // The next line, without its '\n' or "\r\n"; false after the last.
    bool next(Line& line) {
        if (rest_.empty()) return false;
        const std::size_t end = rest_.find('\n');
        line = {rest_.substr(0, end), ++number_};
        if (!line.text.empty() && line.text.back() == '\r') line.text.remove_suffix(1);
        rest_.remove_prefix(end == std::string_view::npos ? rest_.size() : end + 1);
        return true;
    }
    int    read() const { return number_; }  // lines given so far
    std::size_t bytesLeft() const { return rest_.size(); }

private:
    std::string_view rest_;
    int              number_ = 0;
};

struct Field {
    std::string_view text;
    int              column;  // 1-based
};

bool isSpace(char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; }

// The next whitespace-separated field of `line` from `at` on (empty text at the line's end).
Field nextField(std::string_view line, std::size_t& at) {
    while (at < line.size() && isSpace(line[at])) ++at;
    const std::size_t begin = at;
    while (at < line.size() && !isSpace(line[at])) ++at;
    return {line.substr(begin, at - begin), static_cast<int>(begin) + 1};
}

bool blank(std::string_view s) { return std::all_of(s.begin(), s.end(), isSpace); }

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

// The shortest line an atom can have: "H 0 0 0\n".
constexpr std::size_t minAtomLineBytes = 8;

// The frame whose count line is `header`: its atoms appended to `atoms`; `expected` atoms (the
// first frame's) unless it is the first (expected 0).
void parseXyzFrame(Lines& lines, const Line& header, std::size_t expected, int frame, const std::string& file,
                   std::vector<MoleculeAtom>& atoms) {
    std::size_t at = 0;
    const Field head = nextField(header.text, at);
    long count = 0;
    auto [end, ec] = std::from_chars(head.text.data(), head.text.data() + head.text.size(), count);
    if (ec != std::errc{} || end != head.text.data() + head.text.size() || count < 0)
        fail(file, header.number, head.column,
             fmt::format("expected the number of atoms{}, found '{}'", frame > 1 ? fmt::format(" of frame {}", frame) : "",
                         head.text));
    if (count == 0) fail(file, header.number, head.column, "the file has no atoms");
    if (expected != 0 && static_cast<std::size_t>(count) != expected)
        fail(file, header.number, head.column,
             fmt::format("frame {} has {} atom{}, frame 1 has {}: every frame of a trajectory holds the same atoms",
                         frame, count, count == 1 ? "" : "s", expected));
    Line line;
    const bool comment = lines.next(line);
    // A count larger than the rest of the file can hold is an error at the file's end, not an allocation.
    atoms.reserve(atoms.size() +
                  std::min<std::size_t>(static_cast<std::size_t>(count), lines.bytesLeft() / minAtomLineBytes + 1));
    // Consecutive lines mostly name the same element: the last one found is tried first.
    std::string_view lastName;
    const Element* last = nullptr;
    for (long k = 0; k < count; ++k) {
        const bool got = comment && lines.next(line);
        if (!got || blank(line.text))
            fail(file, got ? line.number : lines.read() + 1, 1,
                 fmt::format("expected atom {} of {} ('Element x y z'), found {}", k + 1, count,
                             got ? "an empty line" : "the end of the file"));
        at = 0;
        const Field name = nextField(line.text, at);
        if (name.text != lastName) {
            last = &element(name.text, file, line.number, name.column);
            lastName = name.text;
        }
        Vec3 p;
        for (int axis = 0; axis < 3; ++axis) {
            const Field f = nextField(line.text, at);
            if (f.text.empty())
                fail(file, line.number, static_cast<int>(line.text.size()) + 1,
                     fmt::format("expected the {} coordinate after '{}'", "xyz"[axis], name.text));
            if (!parseNumber(f.text, p[axis]))
                fail(file, line.number, f.column,
                     fmt::format("expected the {} coordinate (a number), found '{}'", "xyz"[axis], f.text));
        }
        atoms.push_back({last, p});
    }
}

}  // namespace

Molecule parseXyz(std::string_view text, const std::string& file) {
    Lines lines(text);
    Line header;
    if (!lines.next(header) || blank(header.text)) fail(file, 1, 1, "expected the number of atoms on the first line");
    Molecule molecule;
    parseXyzFrame(lines, header, 0, 1, file, molecule.atoms);
    std::vector<MoleculeAtom> frame;
    for (int number = 2;; ++number) {
        int firstBlank = 0;  // the first blank line before the next count, if any
        bool got;
        while ((got = lines.next(header)) && blank(header.text))
            if (firstBlank == 0) firstBlank = header.number;
        if (!got) break;  // blank lines to the end
        if (firstBlank != 0)
            fail(file, firstBlank, 1, fmt::format("expected the number of atoms of frame {}, found an empty line", number));
        frame.clear();
        parseXyzFrame(lines, header, molecule.atoms.size(), number, file, frame);
        std::vector<Vec3>& positions = molecule.laterModels.emplace_back();
        positions.reserve(frame.size());
        for (const MoleculeAtom& atom : frame) positions.push_back(atom.position);
    }
    return molecule;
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
    const StructureModels structure = readStructure(text, format, fileName, [](int z) { return findElement(z) != nullptr; });
    Molecule molecule;
    molecule.hasResidues = true;
    for (const StructureAtom& a : structure.atoms)
        molecule.atoms.push_back({findElement(a.element), {a.x, a.y, a.z}, a.chain, a.residue, a.water});
    for (const std::vector<StructureModels::Position>& model : structure.laterModels) {
        std::vector<Vec3>& positions = molecule.laterModels.emplace_back();
        positions.reserve(model.size());
        for (const StructureModels::Position& p : model) positions.push_back({p.x, p.y, p.z});
    }
    return molecule;
}

Molecule parseMolecule(std::string_view text, MoleculeFormat format, const std::string& fileName) {
    if (format == MoleculeFormat::Xyz) return parseXyz(text, fileName);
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
// are), charged to `memory` as they are read: a plain file's size before reading, a gzipped
// file's bytes as they inflate, so a small .gz cannot inflate past the bound.
std::string readMoleculeFile(const std::string& path, const std::string& shownName, MemoryBudget& memory) {
    auto fail = [&](const std::string& message) { throw Error(SourceLocation{shownName, 0, 0}, message); };
    const auto tooLarge = [&](std::uint64_t needed) {
        fail(memory.refusal("the molecule file", memory.estimate() + needed));
    };
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) fail(fmt::format("cannot open molecule file '{}': it is a folder", shownName));
    const std::uintmax_t size = std::filesystem::file_size(path, ec);
    if (!ec && !memory.fits(size)) tooLarge(size);
    const std::unique_ptr<gzFile_s, int (*)(gzFile)> file(gzopen(path.c_str(), "rb"), &gzclose);
    if (!file) fail(fmt::format("cannot open molecule file '{}'", shownName));
    std::string text;
    if (!ec) text.reserve(static_cast<std::size_t>(size));  // a plain file's exact size: read without growing
    constexpr std::size_t chunk = 1 << 20;
    for (;;) {
        const std::size_t at = text.size();
        text.resize(at + chunk);
        const int count = gzread(file.get(), text.data() + at, static_cast<unsigned>(chunk));
        if (count < 0) fail(fmt::format("cannot read molecule file '{}': {}", shownName, gzipError(file.get(), path)));
        text.resize(at + static_cast<std::size_t>(count));
        if (count == 0) break;
        if (!memory.fits(text.size())) tooLarge(text.size());
    }
    // A gzip stream cut short reads as far as it goes without an error from gzread.
    if (const std::string error = gzipError(file.get(), path); !error.empty())
        fail(fmt::format("cannot read molecule file '{}': {}", shownName, error));
    return text;
}

}  // namespace

Molecule loadMolecule(const std::string& path, const std::string& shownName, const MoleculeSelection& selection,
                      MemoryBudget& memory) {
    const MoleculeFormat format = moleculeFormat(path, shownName);
    Molecule molecule;
    {
        const std::string text = readMoleculeFile(path, shownName, memory);
        molecule = parseMolecule(text, format, shownName);
    }
    std::vector<bool> dropped(molecule.atoms.size());
    for (std::size_t i = 0; i < dropped.size(); ++i) {
        const MoleculeAtom& atom = molecule.atoms[i];
        dropped[i] = (!selection.waters && atom.water) || (!selection.hydrogens && atom.element->number == 1);
    }
    const auto drop = [&](auto& atoms) {  // the first model's atoms, or a later model's positions of them
        std::size_t i = 0;
        std::erase_if(atoms, [&](const auto&) { return dropped[i++]; });
        atoms.shrink_to_fit();
    };
    drop(molecule.atoms);
    for (std::vector<Vec3>& positions : molecule.laterModels) drop(positions);
    if (molecule.atoms.empty())
        throw Error(SourceLocation{shownName, 0, 0}, "no atoms are left once waters and hydrogens are left out");
    // Each later model of a trajectory keeps a position per atom.
    const std::uint64_t bytes =
        molecule.atoms.size() * (estimatedAtomBytes + molecule.laterModels.size() * sizeof(Vec3));
    if (!memory.reserve(bytes))
        throw Error(SourceLocation{shownName, 0, 0},
                    memory.refusal(fmt::format("the molecule of {} atoms", molecule.atoms.size()), memory.estimate() + bytes));
    return molecule;
}

Molecule loadMolecule(const std::string& path, const std::string& shownName, const MoleculeSelection& selection) {
    MemoryBudget memory = MemoryBudget::ofMachine();
    return loadMolecule(path, shownName, selection, memory);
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
