// PDB and PDBx/mmCIF through gemmi (Debian's gemmi-dev; Wojdyr 2022, "GEMMI: A library for
// structural biology", JOSS 7, 4200): its readers build the model, chain, residue and atom
// hierarchy, and this file turns the first model into StructureAtoms. gemmi's errors become
// Errors at the file and line it names: a PDB "Problem in line N", a CIF syntax error's line and
// column (PEGTL's parse_error). gemmi's PDB reader does not check numbers (a coordinate column
// that is not a number reads as whatever prefix parses), so the coordinate columns of ATOM and
// HETATM records are checked first, here; a CIF coordinate that is not a number reads as NaN,
// and is reported with the row's atom id.
//
// Every alternate location is kept, as gemmi's readers keep them and as PyMOL and VMD draw them
// by default.
//
// This file alone includes gemmi, and it is C++17: clang 14 (the fuzz build's compiler) cannot
// compile gemmi's CIF document types against libstdc++ 12 in C++20, whose constexpr std::vector
// then needs the element type complete where gemmi declares a vector of it. gemmi shifts
// negative values left (a negative residue number in its hash of residue ids, a byte over 0x7F
// as a signed char in its record test): defined since C++20 (P1236R1) and the same arithmetic
// on every compiler, but undefined in C++17, so UBSan's shift-base check is off for this file
// (cmake/sources_implicit.cmake); fuzz regressions keep the inputs that tripped it.
#include <cctype>
#include <charconv>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gemmi/cif.hpp>
#include <gemmi/mmcif.hpp>
#include <gemmi/pdb.hpp>

#include "core/error.h"
#include "scene/read_structure.h"

namespace raycast {
namespace {

[[noreturn]] void fail(const std::string& file, int line, int column, const std::string& message) {
    throw Error(SourceLocation{file, line, column}, message);
}

std::string_view trim(std::string_view s) {
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
    return s;
}

// Calls f(line, number, newline) for each line of the text, numbered from 1, without its '\n'
// (newline: whether one ended it), until f returns false.
template <class F>
void forEachLine(std::string_view text, F&& f) {
    for (int number = 1; !text.empty(); ++number) {
        const std::size_t end = text.find('\n');
        const std::string_view line = text.substr(0, end);
        text.remove_prefix(end == std::string_view::npos ? text.size() : end + 1);
        if (!f(line, number, end != std::string_view::npos)) return;
    }
}

// The coordinates of ATOM and HETATM records (columns 31-38, 39-46, 47-54, wwPDB format 3.3)
// must be finite numbers; gemmi reports records too short to hold them. A NUL byte is no text
// (gemmi copies records as C strings, which would end there).
void checkPdbText(std::string_view text, const std::string& file) {
    forEachLine(text, [&](std::string_view line, int number, bool) {
        if (const std::size_t nul = line.find('\0'); nul != std::string_view::npos)
            fail(file, number, static_cast<int>(nul) + 1, "a NUL byte, which a PDB file (text) cannot hold");
        const std::string_view record = line.substr(0, 6);
        if (trim(record) == "END") return false;  // gemmi reads no further
        if ((record != "ATOM  " && record != "HETATM") || line.size() < 54) return true;
        for (int axis = 0; axis < 3; ++axis) {
            const int column = 31 + 8 * axis;
            const std::string_view field = trim(line.substr(column - 1, 8));
            double value = 0;
            const char* first = field.data() + (!field.empty() && field.front() == '+');
            const auto [ptr, ec] = std::from_chars(first, field.data() + field.size(), value);
            if (ec != std::errc{} || ptr != field.data() + field.size() || field.empty() || !std::isfinite(value))
                fail(file, number, column,
                     fmt::format("expected the {} coordinate (a number in columns {}-{}), found '{}'", "xyz"[axis],
                                 column, column + 7, field));
        }
        return true;
    });
}

// The line of the first ATOM or HETATM record with this serial number (columns 7-11), for
// messages about an atom gemmi has read; 0 if none is found.
int pdbLineOfSerial(std::string_view text, int serial) {
    int found = 0;
    forEachLine(text, [&](std::string_view line, int number, bool) {
        const std::string_view record = line.substr(0, 6);
        if ((record == "ATOM  " || record == "HETATM") && line.size() >= 11) {
            const std::string_view field = trim(line.substr(6, 5));
            int value = 0;
            const auto [ptr, ec] = std::from_chars(field.data(), field.data() + field.size(), value);
            if (ec == std::errc{} && ptr == field.data() + field.size() && value == serial) found = number;
        }
        return found == 0;
    });
    return found;
}

// gemmi reports a PDB problem as "Problem in line N: ...".
[[noreturn]] void failFromGemmi(const std::string& file, const std::string& what) {
    constexpr std::string_view prefix = "Problem in line ";
    int line = 0;
    std::string_view message = what;
    if (message.substr(0, prefix.size()) == prefix) {
        message.remove_prefix(prefix.size());
        const auto [ptr, ec] = std::from_chars(message.data(), message.data() + message.size(), line);
        if (ec == std::errc{} && ptr < message.data() + message.size() && *ptr == ':') {
            message.remove_prefix(static_cast<std::size_t>(ptr - message.data()) + 1);
            message = trim(message);
        } else {
            line = 0;
            message = what;
        }
    }
    // gemmi quotes the whole offending line after a newline; the location says where it is.
    message = message.substr(0, message.find('\n'));
    fail(file, line, line ? 1 : 0, std::string(message));
}

// Two repairs of PDB records before gemmi reads them, neither changing what a record says:
// - gemmi 0.5.7 reads a LINK or SSBOND record's distance from columns 74-78 once the record is
//   longer than 73 characters, past the end of a shorter one (AddressSanitizer found it through
//   fuzz_pdb). Its copies of SSBOND, LINK and CISPEP records are what it reads alone after the
//   file, so those lines are padded with blanks to the format's 80 columns: PDB records are
//   fixed columns, blank where a field is absent.
// - Files of the format before 1996 (PDB entry 1HPV as PyMOL's tutorial ships it) keep the
//   entry's id and a line number in columns 73-80 of every record, where the format now has the
//   element (77-78) and the charge (79-80). gemmi already takes the element from the atom name
//   when columns 77-78 hold no letter, but reads "86" as a charge and stops ("Wrong format for
//   charge"); columns 79-80 of an ATOM or HETATM record that hold no charge (a digit and a sign,
//   either way round) are blanked, as VMD and PyMOL ignore them.
// - Without element columns gemmi takes a name written from column 13 as a two-letter element.
//   Where those two letters are no element ("CH3 " of AMBER's ACE) or one raycast has no radius
//   for ("NH1 " of ARG as nihonium, in files that write every name from column 13), one letter
//   of the name is taken, as PyMOL reads such files (elementFromName): that element is written
//   into columns 77-78.
bool isCharge(char a, char b) {
    auto digit = [](char c) { return c >= '0' && c <= '9'; };
    auto sign = [](char c) { return c == '+' || c == '-'; };
    return (a == ' ' && b == ' ') || (digit(a) && sign(b)) || (sign(a) && digit(b));
}

bool isLetter(std::string_view line, std::size_t i) { return i < line.size() && std::isalpha(static_cast<unsigned char>(line[i])); }

// The element to write into columns 77-78 of an ATOM or HETATM record where gemmi would find
// none raycast knows, or 0: with no letter in columns 77-78 and a name whose two letters from
// column 13 are no element with a radius (and not the four-character name gemmi takes for
// hydrogen), the name's first letter if it is an element, else its second ("AC5 " of Ap5A, a
// carbon, in PyMOL's test files).
char elementFromName(std::string_view line, bool (*hasElement)(int atomicNumber)) {
    if (isLetter(line, 76) || isLetter(line, 77) || !isLetter(line, 12) || !isLetter(line, 13)) return 0;
    if (std::toupper(static_cast<unsigned char>(line[12])) == 'H' && line.size() > 15 && line[15] != ' ') return 0;
    auto known = [&](std::string_view symbol) {
        const gemmi::Element e{std::string(symbol)};
        return e != gemmi::El::X && hasElement(e.atomic_number());
    };
    if (known(line.substr(12, 2))) return 0;
    if (known(line.substr(12, 1))) return line[12];
    if (known(line.substr(13, 1))) return line[13];
    return 0;
}

std::string repairRecords(std::string_view text, bool (*hasElement)(int atomicNumber)) {
    std::string repaired;
    repaired.reserve(text.size());
    forEachLine(text, [&](std::string_view line, int, bool newline) {
        const bool cr = !line.empty() && line.back() == '\r';
        if (cr) line.remove_suffix(1);
        const std::size_t start = repaired.size();
        repaired.append(line);
        std::string record(line.substr(0, 6));
        for (char& c : record) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
        const std::string_view kind = std::string_view(record).substr(0, 4);
        if ((kind == "SSBO" || kind == "LINK" || kind == "CISP") && line.size() < 80)
            repaired.append(80 - line.size(), ' ');
        if (record == "ATOM  " || record == "HETATM") {
            char* columns = repaired.data() + start;  // columns[c - 1] is column c
            if (line.size() >= 79 && !isCharge(columns[78], line.size() >= 80 ? columns[79] : ' ')) {
                columns[78] = ' ';
                if (line.size() >= 80) columns[79] = ' ';
            }
            if (const char element = elementFromName(line, hasElement)) {
                if (line.size() < 78) repaired.append(78 - line.size(), ' ');
                repaired[start + 76] = ' ';
                repaired[start + 77] = element;
            }
        }
        if (cr) repaired.push_back('\r');
        if (newline) repaired.push_back('\n');
        return true;
    });
    return repaired;
}

// gemmi reads many mmCIF categories into a Structure and converts integers with a loop that
// overflows int on a long digit string (UBSan stopped fuzz_mmcif on an atom id of eleven
// digits). Only _atom_site holds what is drawn, so every other category is dropped, and the
// integer columns of _atom_site that gemmi converts must hold integers that fit.
void keepAtomSitesOnly(gemmi::cif::Document& document, const std::string& file) {
    for (gemmi::cif::Block& block : document.blocks)
        for (gemmi::cif::Item& item : block.items)
            if (!item.has_prefix("_atom_site.")) item.erase();
    static const std::vector<std::string> integers = {"id", "?label_seq_id", "?auth_seq_id", "?pdbx_formal_charge",
                                                      "?pdbx_tls_group_id"};  // find() wants the first required
    for (gemmi::cif::Block& block : document.blocks) {
        gemmi::cif::Table table = block.find("_atom_site.", integers);
        if (!table.ok()) continue;
        const gemmi::cif::Item* loop = block.find_loop_item("_atom_site.id");
        const int line = loop ? loop->line_number : 0;
        int rowNumber = 0;
        for (auto row : table) {
            ++rowNumber;
            for (std::size_t column = 0; column < integers.size(); ++column) {
                if (!row.has(column) || gemmi::cif::is_null(row[column])) continue;
                const std::string& value = row[column];
                const char* first = value.data() + (value[0] == '+');
                const char* last = first + (*first == '-');
                while (last < value.data() + value.size() && *last >= '0' && *last <= '9') ++last;
                int number = 0;
                if (std::from_chars(first, last, number).ec == std::errc::result_out_of_range)
                    fail(file, line > 0 ? line : 0, line > 0 ? 1 : 0,
                         fmt::format("row {} of _atom_site: {} '{}' is an integer too large", rowNumber,
                                     integers[column].substr(integers[column][0] == '?'), value));
            }
        }
    }
}

gemmi::Structure readGemmi(std::string_view text, MoleculeFormat format, const std::string& file,
                           bool (*hasElement)(int atomicNumber)) {
    try {
        if (format == MoleculeFormat::Pdb) {
            checkPdbText(text, file);
            const std::string repaired = repairRecords(text, hasElement);
            return gemmi::read_pdb_from_memory(repaired.data(), repaired.size(), file);
        }
        gemmi::cif::Document document = gemmi::cif::read_memory(text.data(), text.size(), file.c_str());
        if (document.blocks.empty()) fail(file, 0, 0, "the file has no data_ block");
        keepAtomSitesOnly(document, file);
        return gemmi::make_structure(document);
    } catch (const tao::pegtl::parse_error& e) {
        const auto& at = e.positions().front();
        fail(file, static_cast<int>(at.line), static_cast<int>(at.column), std::string(e.message()));
    } catch (const Error&) {
        throw;
    } catch (const std::exception& e) {
        failFromGemmi(file, e.what());
    }
}

// Names numbered in order of first appearance (VMD's colour categories).
class NameNumbers {
public:
    std::uint32_t operator()(const std::string& name) {
        return names_.emplace(name, static_cast<std::uint32_t>(names_.size())).first->second;
    }

private:
    std::map<std::string, std::uint32_t> names_;
};

}  // namespace

std::vector<StructureAtom> readStructure(std::string_view text, MoleculeFormat format, const std::string& file,
                                         bool (*hasElement)(int atomicNumber)) {
    const gemmi::Structure structure = readGemmi(text, format, file, hasElement);
    std::vector<StructureAtom> atoms;
    if (structure.models.empty()) fail(file, 0, 0, "the file has no atoms");
    NameNumbers chains, residues;
    for (const gemmi::Chain& chain : structure.models.front().chains) {
        const std::uint32_t chainNumber = chains(chain.name);
        for (const gemmi::Residue& residue : chain.residues) {
            const std::uint32_t residueNumber = residues(residue.name);
            for (const gemmi::Atom& atom : residue.atoms) {
                auto where = [&] { return format == MoleculeFormat::Pdb ? pdbLineOfSerial(text, atom.serial) : 0; };
                auto who = [&] {
                    return fmt::format("atom {} ('{}' of {} {}{})", atom.serial, atom.name, residue.name, chain.name,
                                       residue.seqid.str());
                };
                if (!(std::isfinite(atom.pos.x) && std::isfinite(atom.pos.y) && std::isfinite(atom.pos.z)))
                    fail(file, where(), 0, fmt::format("{}: its coordinates are not all numbers", who()));
                const int number = atom.element.atomic_number();
                if (atom.element == gemmi::El::X || !hasElement(number)) {
                    const int line = where();
                    fail(file, line, line ? 77 : 0,
                         atom.element == gemmi::El::X
                             ? fmt::format("{}: unknown element", who())
                             : fmt::format("{}: no radius and colour for element '{}'", who(), atom.element.name()));
                }
                atoms.push_back({number, atom.pos.x, atom.pos.y, atom.pos.z, chainNumber, residueNumber, residue.is_water()});
            }
        }
    }
    if (atoms.empty()) fail(file, 0, 0, "the file has no atoms (no ATOM or HETATM records, or no _atom_site loop)");
    return atoms;
}

}  // namespace raycast
