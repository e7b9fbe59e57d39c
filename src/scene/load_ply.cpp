#include "scene/load_ply.h"

#include <bit>
#include <cmath>

#include <fmt/format.h>

#include "scene/mesh_file.h"

namespace raycast {
namespace {

enum class Type : std::uint8_t { Int8, Uint8, Int16, Uint16, Int32, Uint32, Float32, Float64 };

struct TypeName {
    std::string_view name;
    Type type;
};
constexpr TypeName typeNames[] = {
    {"char", Type::Int8},     {"int8", Type::Int8},       {"uchar", Type::Uint8},    {"uint8", Type::Uint8},
    {"short", Type::Int16},   {"int16", Type::Int16},     {"ushort", Type::Uint16},  {"uint16", Type::Uint16},
    {"int", Type::Int32},     {"int32", Type::Int32},     {"uint", Type::Uint32},    {"uint32", Type::Uint32},
    {"float", Type::Float32}, {"float32", Type::Float32}, {"double", Type::Float64}, {"float64", Type::Float64},
};

// The range of an integer type, as doubles (every bound is exactly representable).
struct Range {
    double lo, hi;
};
Range rangeOf(Type t) {
    switch (t) {
        case Type::Int8: return {-0x1p7, 0x1p7 - 1};
        case Type::Uint8: return {0, 0x1p8 - 1};
        case Type::Int16: return {-0x1p15, 0x1p15 - 1};
        case Type::Uint16: return {0, 0x1p16 - 1};
        case Type::Int32: return {-0x1p31, 0x1p31 - 1};
        case Type::Uint32: return {0, 0x1p32 - 1};
        case Type::Float32: case Type::Float64: break;
    }
    return {-INFINITY, INFINITY};
}
bool isInteger(Type t) { return t != Type::Float32 && t != Type::Float64; }

std::string_view nameOf(Type t) {
    for (const TypeName& n : typeNames)
        if (n.type == t) return n.name;
    return {};
}

std::size_t sizeOf(Type t) {
    switch (t) {
        case Type::Int8: case Type::Uint8: return 1;
        case Type::Int16: case Type::Uint16: return 2;
        case Type::Int32: case Type::Uint32: case Type::Float32: return 4;
        case Type::Float64: return 8;
    }
    return 0;
}

struct Property {
    std::string name;
    Type type = Type::Float32;
    bool list = false;
    Type countType = Type::Uint8;  // for lists
};

struct Element {
    std::string name;
    std::int64_t count = 0;
    std::vector<Property> properties;
    int line = 0;
};

enum class Format { Ascii, BinaryLittle, BinaryBig };

// The values of the file's data section, one at a time, in either encoding.
class DataReader {
public:
    DataReader(const std::string& path, std::string_view data, std::size_t dataOffset, Format format)
        : path_(path), data_(data), base_(dataOffset), format_(format), lines_(data) {}

    // Starts the next element item; ASCII items are one line each.
    void beginItem(const Element& element, std::int64_t item) {
        if (format_ != Format::Ascii) return;
        std::string_view line;
        if (!lines_.next(line)) fail(fmt::format("unexpected end of file: expected {} {} of {}", element.name, item, element.count));
        fields_ = Fields(line);
    }

    double value(Type type) {
        if (format_ == Format::Ascii) {
            double v;
            if (!fields_.number(v)) fail("expected another number on this line");
            // An ASCII value of an integer property must be an integer its type can hold; the test
            // stays in double, since converting an out-of-range double is undefined behaviour.
            if (const Range r = rangeOf(type); isInteger(type) && !(v >= r.lo && v <= r.hi && std::floor(v) == v))
                fail(fmt::format("expected an integer from {} to {} (a PLY '{}'), found {}", r.lo, r.hi, nameOf(type), v));
            return v;
        }
        const std::size_t n = sizeOf(type);
        if (data_.size() - pos_ < n) fail(fmt::format("truncated data: the file ends inside a {}-byte value", n));
        // Assemble the value's bits in the file's byte order, independent of the machine's.
        std::uint64_t bits = 0;
        const auto* bytes = reinterpret_cast<const unsigned char*>(data_.data() + pos_);
        for (std::size_t i = 0; i < n; ++i)
            bits |= std::uint64_t{bytes[i]} << (8 * (format_ == Format::BinaryBig ? n - 1 - i : i));
        pos_ += n;
        switch (type) {
            case Type::Int8: return static_cast<std::int8_t>(bits);
            case Type::Uint8: return static_cast<std::uint8_t>(bits);
            case Type::Int16: return static_cast<std::int16_t>(bits);
            case Type::Uint16: return static_cast<std::uint16_t>(bits);
            case Type::Int32: return static_cast<std::int32_t>(bits);
            case Type::Uint32: return static_cast<std::uint32_t>(bits);
            case Type::Float32: return std::bit_cast<float>(static_cast<std::uint32_t>(bits));
            case Type::Float64: return std::bit_cast<double>(bits);
        }
        return 0;
    }

    // Bytes (binary) or lines (ASCII) left: no count may promise more items than that.
    std::size_t remaining() const { return format_ == Format::Ascii ? data_.size() - lines_.consumed(data_) : data_.size() - pos_; }
    std::size_t itemStart() const { return pos_; }

    [[noreturn]] void fail(const std::string& message) const {
        if (format_ == Format::Ascii) failAtLine(path_, headerLines_ + lines_.lineNumber(), message);
        failAtByte(path_, base_ + pos_, message);
    }
    [[noreturn]] void failAtItem(std::size_t itemStart, const std::string& message) const {
        if (format_ == Format::Ascii) failAtLine(path_, headerLines_ + lines_.lineNumber(), message);
        failAtByte(path_, base_ + itemStart, message);
    }
    void setHeaderLines(int n) { headerLines_ = n; }

private:
    const std::string& path_;
    std::string_view data_;
    std::size_t base_;
    Format format_;
    std::size_t pos_ = 0;
    LineReader lines_;
    Fields fields_{{}};
    int headerLines_ = 0;
};

struct Header {
    Format format = Format::Ascii;
    std::vector<Element> elements;
    std::size_t dataOffset = 0;
    int lines = 0;  // header lines, for ASCII data line numbers
};

Header readHeader(const std::string& path, std::string_view text) {
    Header h;
    LineReader lines(text);
    std::string_view line;
    if (!lines.next(line) || line != "ply") failAtLine(path, 1, "not a PLY file: the first line must be 'ply'");
    bool haveFormat = false;
    while (true) {
        if (!lines.next(line)) failAtLine(path, lines.lineNumber(), "unexpected end of file in the PLY header (no 'end_header')");
        const int at = lines.lineNumber();
        Fields f(line);
        std::string_view keyword;
        f.word(keyword);
        if (keyword == "end_header") break;
        if (keyword == "comment" || keyword == "obj_info") continue;
        if (keyword == "format") {
            std::string_view name, version;
            f.word(name);
            f.word(version);
            if (name == "ascii") h.format = Format::Ascii;
            else if (name == "binary_little_endian") h.format = Format::BinaryLittle;
            else if (name == "binary_big_endian") h.format = Format::BinaryBig;
            else failAtLine(path, at, fmt::format("unknown PLY format '{}'", name));
            if (version != "1.0") failAtLine(path, at, fmt::format("unsupported PLY version '{}'", version));
            haveFormat = true;
        } else if (keyword == "element") {
            Element e;
            std::string_view name;
            if (!f.word(name) || !f.integer(e.count) || e.count < 0) failAtLine(path, at, "expected 'element <name> <count>'");
            e.name = name;
            e.line = at;
            h.elements.push_back(std::move(e));
        } else if (keyword == "property") {
            if (h.elements.empty()) failAtLine(path, at, "'property' before any 'element'");
            Property p;
            std::string_view type, name;
            f.word(type);
            auto parseType = [&](std::string_view word) {
                for (const TypeName& t : typeNames)
                    if (t.name == word) return t.type;
                failAtLine(path, at, fmt::format("unknown PLY property type '{}'", word));
            };
            if (type == "list") {
                std::string_view countType, itemType;
                f.word(countType);
                f.word(itemType);
                p.list = true;
                p.countType = parseType(countType);
                p.type = parseType(itemType);
                if (p.countType == Type::Float32 || p.countType == Type::Float64)
                    failAtLine(path, at, "a list's count must have an integer type");
            } else {
                p.type = parseType(type);
            }
            if (!f.word(name)) failAtLine(path, at, "expected the property's name");
            p.name = name;
            h.elements.back().properties.push_back(std::move(p));
        } else {
            failAtLine(path, at, fmt::format("unknown PLY header keyword '{}'", keyword));
        }
    }
    if (!haveFormat) failAtLine(path, lines.lineNumber(), "the PLY header has no 'format' line");
    h.dataOffset = lines.consumed(text);
    h.lines = lines.lineNumber();
    return h;
}

int findProperty(const Element& e, std::string_view name) {
    for (std::size_t i = 0; i < e.properties.size(); ++i)
        if (e.properties[i].name == name) return static_cast<int>(i);
    return -1;
}

}  // namespace

MeshGeometry loadPly(const std::string& path) {
    const MeshFileBytes file(path);
    const std::string_view text = file.text();
    const Header header = readHeader(path, text);
    DataReader data(path, std::string_view(text).substr(header.dataOffset), header.dataOffset, header.format);
    data.setHeaderLines(header.lines);

    const Element* vertexElement = nullptr;
    const Element* faceElement = nullptr;
    for (const Element& e : header.elements) {
        if (e.name == "vertex") vertexElement = &e;
        if (e.name == "face") faceElement = &e;
    }
    if (!vertexElement) failAtLine(path, header.lines, "the PLY file has no 'vertex' element");
    if (!faceElement) failAtLine(path, header.lines, "the PLY file has no 'face' element");
    const int xyz[3] = {findProperty(*vertexElement, "x"), findProperty(*vertexElement, "y"), findProperty(*vertexElement, "z")};
    const int nxyz[3] = {findProperty(*vertexElement, "nx"), findProperty(*vertexElement, "ny"), findProperty(*vertexElement, "nz")};
    for (int a = 0; a < 3; ++a)
        if (xyz[a] < 0 || vertexElement->properties[xyz[a]].list)
            failAtLine(path, vertexElement->line, fmt::format("the 'vertex' element has no scalar property '{}'", "xyz"[a]));
    const bool normals = nxyz[0] >= 0 && nxyz[1] >= 0 && nxyz[2] >= 0;
    // Texture coordinates: `u v`, or `s t` where there is no `u v`.
    int uv[2] = {findProperty(*vertexElement, "u"), findProperty(*vertexElement, "v")};
    if (uv[0] < 0 || uv[1] < 0) uv[0] = findProperty(*vertexElement, "s"), uv[1] = findProperty(*vertexElement, "t");
    const bool texcoords = uv[0] >= 0 && uv[1] >= 0;
    for (int a = 0; a < 2 && texcoords; ++a)
        if (vertexElement->properties[uv[a]].list)
            failAtLine(path, vertexElement->line,
                       fmt::format("the 'vertex' element's texture coordinate '{}' must be a scalar property",
                                   vertexElement->properties[uv[a]].name));
    int indexList = findProperty(*faceElement, "vertex_indices");
    if (indexList < 0) indexList = findProperty(*faceElement, "vertex_index");
    if (indexList < 0 || !faceElement->properties[indexList].list)
        failAtLine(path, faceElement->line, "the 'face' element has no list property 'vertex_indices'");

    MeshGeometry mesh;
    const std::size_t vertexCount = static_cast<std::size_t>(vertexElement->count);
    std::vector<std::int64_t> corners;
    double values[8] = {};  // x, y, z, nx, ny, nz, u, v
    for (const Element& e : header.elements) {
        // Every item takes at least a byte (binary) or a line (ASCII).
        if (static_cast<std::size_t>(e.count) > data.remaining())
            data.fail(fmt::format("truncated data: {} {} items announced, the rest of the file is too short", e.count, e.name));
        const bool isVertex = &e == vertexElement, isFace = &e == faceElement;
        if (isVertex) {
            mesh.positions.reserve(vertexCount);
            if (normals) mesh.normals.reserve(vertexCount);
            if (texcoords) mesh.texcoords.reserve(vertexCount);
        }
        if (isFace) mesh.indices.reserve(3 * static_cast<std::size_t>(e.count));
        for (std::int64_t item = 0; item < e.count; ++item) {
            data.beginItem(e, item);
            const std::size_t start = data.itemStart();
            for (std::size_t pi = 0; pi < e.properties.size(); ++pi) {
                const Property& p = e.properties[pi];
                if (p.list) {
                    const double n = data.value(p.countType);
                    if (n < 0) data.fail(fmt::format("negative list length {}", n));
                    if (isFace && static_cast<int>(pi) == indexList) corners.clear();
                    for (std::int64_t k = 0; k < static_cast<std::int64_t>(n); ++k) {
                        const double v = data.value(p.type);
                        if (isFace && static_cast<int>(pi) == indexList) {
                            // A float-typed index list (legal, if odd) is not range-checked by
                            // value(): test in double before converting (addPolygon checks the
                            // vertex count).
                            if (!(std::floor(v) == v && std::fabs(v) <= 0x1p62))
                                data.failAtItem(start, fmt::format("face {}: vertex index {} is not a valid index", item, v));
                            corners.push_back(static_cast<std::int64_t>(v));
                        }
                    }
                } else {
                    const double v = data.value(p.type);
                    if (isVertex) {
                        for (int a = 0; a < 3; ++a) {
                            if (static_cast<int>(pi) == xyz[a]) values[a] = v;
                            if (static_cast<int>(pi) == nxyz[a]) values[3 + a] = v;
                        }
                        for (int a = 0; a < 2; ++a)
                            if (static_cast<int>(pi) == uv[a]) values[6 + a] = v;
                    }
                }
            }
            if (isVertex) {
                if (std::string bad = badCoordinates(values[0], values[1], values[2]); !bad.empty())
                    data.failAtItem(start, fmt::format("vertex {}: {}", item, bad));
                mesh.positions.push_back({static_cast<float>(values[0]), static_cast<float>(values[1]), static_cast<float>(values[2])});
                if (normals)
                    mesh.normals.push_back({static_cast<float>(values[3]), static_cast<float>(values[4]), static_cast<float>(values[5])});
                if (texcoords) {
                    const Float2 t{static_cast<float>(values[6]), static_cast<float>(values[7])};
                    if (!std::isfinite(t.u) || !std::isfinite(t.v))
                        data.failAtItem(start, fmt::format("vertex {}: texture coordinates must be finite float numbers, found {}, {}",
                                                           item, values[6], values[7]));
                    mesh.texcoords.push_back(t);
                }
            } else if (isFace) {
                if (std::string bad = addPolygon(corners, vertexCount, mesh.indices); !bad.empty())
                    data.failAtItem(start, fmt::format("face {}: {}", item, bad));
            }
        }
    }
    return mesh;
}

}  // namespace raycast
