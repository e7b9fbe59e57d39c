// Wavefront OBJ, hand-written rather than tinyobjloader (Debian's libtinyobjloader-dev): that
// parser runs on one thread, keeps a 12-byte index triple per corner and three arrays per face
// beside the text until the caller copies them out, and reads indices with atoi and numbers by
// an approximate conversion that turns malformed text into 0, so the loader had to check every
// statement in a pass of its own. On a 4.8M-triangle file that was most of the load time and
// twice the final mesh in memory (docs/meshes.md, "Loading"). This one reads the file's bytes in
// chunks of whole lines on oneTBB's threads, twice: the first pass counts each chunk's vertices,
// normals, texture coordinates, triangles and lines, so that the second parses every chunk straight into its place in
// the final arrays, with relative indices and line numbers known from the counts before it.
//
// What is read: `v x y z` (anything after the three numbers, a w or a colour, is ignored),
// `vn x y z`, `vt u [v [w]]` (v is 0 when absent, w is ignored) and `f` with corners `v`, `v/vt`,
// `v//vn` or `v/vt/vn` (negative indices count back from the last vertex, normal or texture
// coordinate defined so far). A mesh is smooth when every corner names a normal and textured when
// every corner names texture coordinates; each distinct combination of what the corners name
// becomes one vertex. Other statements are skipped. A line ends at
// '\n', '\r\n' or a lone '\r' (old Mac files); `#` starts a comment.
#include "scene/load_obj.h"

#include <immintrin.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <bit>
#include <charconv>
#include <cmath>
#include <functional>
#include <limits>
#include <optional>
#include <unordered_map>

#include <fmt/format.h>

#include "scene/mesh_file.h"

namespace raycast {
namespace {

constexpr std::size_t chunkBytes = 1 << 20;  // small enough for every thread to get many
constexpr std::uint32_t none = std::numeric_limits<std::uint32_t>::max();

bool isBlank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

// The first of the bytes a, b, c in [p, end), or end: 32 bytes at a time (AVX2), since lines of
// OBJ text are about that long, and a library search (memchr) per byte sought costs a call each.
const char* firstOf(const char* p, const char* end, char a, char b, char c) {
    const __m256i va = _mm256_set1_epi8(a), vb = _mm256_set1_epi8(b), vc = _mm256_set1_epi8(c);
    for (; end - p >= 32; p += 32) {
        const __m256i v = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(p));
        const __m256i hit = _mm256_or_si256(_mm256_or_si256(_mm256_cmpeq_epi8(v, va), _mm256_cmpeq_epi8(v, vb)),
                                            _mm256_cmpeq_epi8(v, vc));
        if (const unsigned mask = static_cast<unsigned>(_mm256_movemask_epi8(hit))) return p + std::countr_zero(mask);
    }
    while (p < end && *p != a && *p != b && *p != c) ++p;
    return p;
}

// Calls f(line, number) for each line of `text` left non-empty once its comment and surrounding
// blanks are removed, `number` counting every line from 1, until f returns false. Returns the
// number of lines. A line ends at '\n', "\r\n" or a lone '\r'.
template <class F>
std::size_t forEachLine(std::string_view text, F&& f) {
    const char* p = text.data();
    const char* const end = p + text.size();
    std::size_t number = 0;
    while (p < end) {
        const char* stop = firstOf(p, end, '\n', '\r', '#');
        const char* lineEnd = stop < end && *stop == '#' ? firstOf(stop, end, '\n', '\r', '\n') : stop;
        const char* next = lineEnd == end ? end : lineEnd + (*lineEnd == '\r' && lineEnd + 1 < end && lineEnd[1] == '\n' ? 2 : 1);
        ++number;
        const char* first = p;
        while (first < stop && isBlank(*first)) ++first;
        while (stop > first && isBlank(stop[-1])) --stop;
        if (first < stop && !f(std::string_view(first, static_cast<std::size_t>(stop - first)), number)) break;
        p = next;
    }
    return number;
}

// The blank-separated words of a line, in order.
class Words {
public:
    explicit Words(std::string_view line) : p_(line.data()), end_(line.data() + line.size()) {}

    bool next(std::string_view& word) {
        while (p_ < end_ && isBlank(*p_)) ++p_;
        if (p_ == end_) return false;
        const char* begin = p_;
        while (p_ < end_ && !isBlank(*p_)) ++p_;
        word = std::string_view(begin, static_cast<std::size_t>(p_ - begin));
        return true;
    }

private:
    const char* p_;
    const char* end_;
};

enum class Statement { Vertex, Normal, Texcoord, Face, Other };

Statement statementOf(std::string_view keyword) {
    if (keyword == "v") return Statement::Vertex;
    if (keyword == "vn") return Statement::Normal;
    if (keyword == "vt") return Statement::Texcoord;
    if (keyword == "f") return Statement::Face;
    return Statement::Other;
}

// A number as std::from_chars reads it (correctly rounded), with a leading '+' allowed.
bool number(std::string_view word, double& value) {
    const char* begin = word.data() + (!word.empty() && word.front() == '+' ? 1 : 0);
    const auto [stop, ec] = std::from_chars(begin, word.data() + word.size(), value);
    return ec == std::errc{} && stop == word.data() + word.size() && begin != stop;
}

bool threeNumbers(Words& words, double (&p)[3]) {
    std::string_view word;
    for (double& c : p)
        if (!words.next(word) || !number(word, c)) return false;
    return true;
}

// A nonzero integer that fits an int, from p up to the first '/' or `end`; p is left there.
bool index(const char*& p, const char* end, int& value) {
    const bool negative = p < end && *p == '-';
    const char* digits = p + negative;
    std::int64_t v = 0;
    for (p = digits; p < end && *p != '/'; ++p) {
        const unsigned d = static_cast<unsigned>(*p - '0');
        if (d > 9 || v > std::numeric_limits<int>::max()) return false;
        v = 10 * v + d;
    }
    if (p == digits || v == 0 || v > std::int64_t{std::numeric_limits<int>::max()} + negative) return false;
    value = static_cast<int>(negative ? -v : v);
    return true;
}

// A face corner `v`, `v/vt`, `v//vn` or `v/vt/vn`, each index a nonzero integer that fits an int;
// `texture` and `normal` are 0 when the corner names none.
bool parseCorner(std::string_view corner, int& vertex, int& texture, int& normal) {
    const char* p = corner.data();
    const char* const end = p + corner.size();
    texture = normal = 0;
    if (!index(p, end, vertex)) return false;
    if (p == end) return true;                             // v
    if (++p < end && *p != '/' && !index(p, end, texture)) return false;
    if (p == end) return texture != 0;                     // v/vt ("v/" has none)
    return ++p < end && index(p, end, normal) && p == end;  // v//vn, v/vt/vn
}

// An OBJ index made 0-based: 1 is the first of its kind, -1 the last defined before the line.
// Out of range when negative or beyond the file's count.
std::int64_t zeroBased(int index, std::size_t definedBefore) {
    return index > 0 ? std::int64_t{index} - 1 : static_cast<std::int64_t>(definedBefore) + index;
}

struct Failure {
    int line = 0;
    std::string message;
};

// One chunk of whole lines, its counts (the first pass) and what its parse found wrong (the
// second). Syntax errors stop the chunk; an index out of range is noted and the parse goes on,
// since whether a normal or texture index matters is known only once every chunk is read.
struct Chunk {
    std::string_view text;
    std::size_t lines = 0, positions = 0, normals = 0, texcoords = 0, triangles = 0;
    // Where the chunk's counts start in the whole file (prefix sums of the counts above).
    std::size_t firstLine = 0, firstPosition = 0, firstNormal = 0, firstTexcoord = 0, firstTriangle = 0;
    bool cornerWithoutNormal = false;      // a corner names no normal, or one before the first
    bool cornerWithoutTexcoord = false;    // likewise for texture coordinates
    std::optional<Failure> syntax;         // the chunk's first malformed statement
    std::optional<Failure> vertexRange;    // its first vertex index out of range
    std::optional<Failure> normalRange;    // its first normal index out of range
    std::optional<Failure> texcoordRange;  // its first texture coordinate index out of range
};

std::vector<Chunk> splitIntoChunks(std::string_view text) {
    std::vector<Chunk> chunks;
    std::size_t begin = 0;
    while (begin < text.size()) {
        // Split after a '\n' only, so that no chunk starts inside a "\r\n" line end.
        std::size_t end = begin + chunkBytes >= text.size() ? text.size() : text.find('\n', begin + chunkBytes);
        end = end == std::string_view::npos ? text.size() : std::min(end + 1, text.size());
        chunks.emplace_back().text = text.substr(begin, end - begin);
        begin = end;
    }
    return chunks;
}

void count(Chunk& chunk) {
    chunk.lines = forEachLine(chunk.text, [&](std::string_view line, std::size_t) {
        Words words(line);
        std::string_view word;
        words.next(word);
        switch (statementOf(word)) {
            case Statement::Vertex: ++chunk.positions; break;
            case Statement::Normal: ++chunk.normals; break;
            case Statement::Texcoord: ++chunk.texcoords; break;
            case Statement::Face: {
                std::size_t corners = 0;
                while (words.next(word)) ++corners;
                if (corners >= 3) chunk.triangles += corners - 2;
                break;
            }
            case Statement::Other: break;
        }
        return true;
    });
}

struct Totals {
    std::size_t positions = 0, normals = 0, texcoords = 0, triangles = 0;
};

// Parses a chunk into the arrays, sized by the first pass: positions, normals and texture
// coordinates (when the file has any), the fans' position indices and, when the file has normals
// or texture coordinates, each corner's index of them.
struct Arrays {
    Float3* positions;
    Float3* normals;
    Float2* texcoords;
    std::uint32_t* indices;
    std::uint32_t* cornerNormals;
    std::uint32_t* cornerTexcoords;
};

// A range failure at `at` for an index out of [0, count), noted once per chunk.
void noteRange(std::optional<Failure>& failure, int at, std::int64_t index, std::size_t count, const char* what) {
    if (!failure && (index < 0 || static_cast<std::size_t>(index) >= count))
        failure = Failure{at, fmt::format("{} index {} is out of range (the file has {} {})", what, index + 1, count,
                                          what == std::string_view("vertex") ? "vertices" : fmt::format("{}s", what))};
}

void parse(Chunk& chunk, const Totals& totals, const Arrays& out) {
    std::size_t positions = chunk.firstPosition, normals = chunk.firstNormal, texcoords = chunk.firstTexcoord;
    std::uint32_t* indices = out.indices + 3 * chunk.firstTriangle;
    std::uint32_t* cornerNormals = out.cornerNormals ? out.cornerNormals + 3 * chunk.firstTriangle : nullptr;
    std::uint32_t* cornerTexcoords = out.cornerTexcoords ? out.cornerTexcoords + 3 * chunk.firstTriangle : nullptr;
    // The fan's first corner and the one before.
    std::uint32_t faceVertices[2], faceNormals[2], faceTexcoords[2];
    forEachLine(chunk.text, [&](std::string_view line, std::size_t lineNumber) {
        const int at = static_cast<int>(chunk.firstLine + lineNumber);
        auto fail = [&](std::string message) {
            chunk.syntax = Failure{at, std::move(message)};
            return false;
        };
        Words words(line);
        std::string_view word;
        words.next(word);
        double p[3];
        switch (statementOf(word)) {
            case Statement::Vertex:
                if (!threeNumbers(words, p)) return fail("expected three numbers after 'v'");
                if (std::string bad = badCoordinates(p[0], p[1], p[2]); !bad.empty()) return fail(std::move(bad));
                out.positions[positions++] = {static_cast<float>(p[0]), static_cast<float>(p[1]), static_cast<float>(p[2])};
                return true;
            case Statement::Normal:
                // Normals need not be finite: where they make no direction, the flat normal shades.
                if (!threeNumbers(words, p)) return fail("expected three numbers after 'vn'");
                out.normals[normals++] = {static_cast<float>(p[0]), static_cast<float>(p[1]), static_cast<float>(p[2])};
                return true;
            case Statement::Texcoord: {
                double t[2] = {0, 0};
                if (!words.next(word) || !number(word, t[0]) || (words.next(word) && !number(word, t[1])))
                    return fail("expected one to three numbers after 'vt'");
                if (!std::isfinite(static_cast<float>(t[0])) || !std::isfinite(static_cast<float>(t[1])))
                    return fail(fmt::format("texture coordinates must be finite float numbers, found {}, {}", t[0], t[1]));
                out.texcoords[texcoords++] = {static_cast<float>(t[0]), static_cast<float>(t[1])};
                return true;
            }
            case Statement::Other: return true;
            case Statement::Face: break;
        }
        int corners = 0;
        while (words.next(word)) {
            int v = 0, t = 0, n = 0;
            if (!parseCorner(word, v, t, n))
                return fail(fmt::format("expected a face corner 'v', 'v/vt', 'v//vn' or 'v/vt/vn' of nonzero integer indices, found '{}'", word));
            const std::int64_t vertex = zeroBased(v, positions);
            noteRange(chunk.vertexRange, at, vertex, totals.positions, "vertex");
            // A corner naming none, or one before the first, leaves the mesh without them.
            const std::int64_t normal = n == 0 ? -1 : zeroBased(n, normals);
            if (normal < 0) chunk.cornerWithoutNormal = true;
            else noteRange(chunk.normalRange, at, normal, totals.normals, "normal");
            const std::int64_t texcoord = t == 0 ? -1 : zeroBased(t, texcoords);
            if (texcoord < 0) chunk.cornerWithoutTexcoord = true;
            else noteRange(chunk.texcoordRange, at, texcoord, totals.texcoords, "texture coordinate");
            const std::uint32_t vi = static_cast<std::uint32_t>(vertex), ni = static_cast<std::uint32_t>(normal),
                                ti = static_cast<std::uint32_t>(texcoord);
            // The fan (c0, c1, c2), (c0, c2, c3), ...
            if (corners < 2) {
                faceVertices[corners] = vi;
                faceNormals[corners] = ni;
                faceTexcoords[corners] = ti;
            } else {
                indices[0] = faceVertices[0], indices[1] = faceVertices[1], indices[2] = vi;
                indices += 3;
                if (cornerNormals) {
                    cornerNormals[0] = faceNormals[0], cornerNormals[1] = faceNormals[1], cornerNormals[2] = ni;
                    cornerNormals += 3;
                }
                if (cornerTexcoords) {
                    cornerTexcoords[0] = faceTexcoords[0], cornerTexcoords[1] = faceTexcoords[1], cornerTexcoords[2] = ti;
                    cornerTexcoords += 3;
                }
                faceVertices[1] = vi;
                faceNormals[1] = ni;
                faceTexcoords[1] = ti;
            }
            ++corners;
        }
        if (corners < 3) return fail(fmt::format("a face needs at least 3 vertex indices, found {}", corners));
        return true;
    });
}

// Each distinct combination of what the corners name (a position, with a normal when the mesh is
// smooth, with texture coordinates when it is textured) becomes one vertex, in the order the
// corners first name it, and the indices are renumbered to those vertices. Most files give a
// position one normal and one texture coordinate: a table per position holds the first
// combination, a hash map the others. An empty corner array is an attribute the mesh goes without.
struct CornerKey {
    std::uint32_t position, normal, texcoord;
    bool operator==(const CornerKey&) const = default;
};
struct CornerKeyHash {
    std::size_t operator()(const CornerKey& k) const {
        return std::hash<std::uint64_t>{}((std::uint64_t{k.position} << 32 | k.normal) * 0x9e3779b97f4a7c15ull ^ k.texcoord);
    }
};

void makeVertices(MeshGeometry& mesh, const MeshArray<std::uint32_t>& cornerNormals,
                  const MeshArray<std::uint32_t>& cornerTexcoords) {
    const bool smooth = !cornerNormals.empty(), textured = !cornerTexcoords.empty();
    const std::size_t n = mesh.positions.size();
    MeshArray<Float3> positions, normals;
    MeshArray<Float2> texcoords;
    positions.reserve(n);
    if (smooth) normals.reserve(n);
    if (textured) texcoords.reserve(n);
    std::vector<std::uint32_t> firstVertex(n, none), firstNormal(smooth ? n : 0), firstTexcoord(textured ? n : 0);
    std::unordered_map<CornerKey, std::uint32_t, CornerKeyHash> others;
    auto add = [&](const CornerKey& k) {
        positions.push_back(mesh.positions[k.position]);
        if (smooth) normals.push_back(mesh.normals[k.normal]);
        if (textured) texcoords.push_back(mesh.texcoords[k.texcoord]);
        return static_cast<std::uint32_t>(positions.size() - 1);
    };
    for (std::size_t i = 0; i < mesh.indices.size(); ++i) {
        const CornerKey k{mesh.indices[i], smooth ? cornerNormals[i] : 0, textured ? cornerTexcoords[i] : 0};
        const std::uint32_t p = k.position;
        if (firstVertex[p] == none) {
            if (smooth) firstNormal[p] = k.normal;
            if (textured) firstTexcoord[p] = k.texcoord;
            firstVertex[p] = add(k);
            mesh.indices[i] = firstVertex[p];
        } else if ((!smooth || firstNormal[p] == k.normal) && (!textured || firstTexcoord[p] == k.texcoord)) {
            mesh.indices[i] = firstVertex[p];
        } else {
            const auto [it, inserted] = others.try_emplace(k, 0);
            if (inserted) it->second = add(k);
            mesh.indices[i] = it->second;
        }
    }
    mesh.positions = std::move(positions);
    mesh.normals = std::move(normals);
    mesh.texcoords = std::move(texcoords);
}

[[noreturn]] void failWith(const std::string& path, const Failure& f) { failAtLine(path, f.line, f.message); }

}  // namespace

MeshGeometry loadObj(const std::string& path) {
    const MeshFileBytes file(path);
    std::vector<Chunk> chunks = splitIntoChunks(file.text());
    tbb::parallel_for(std::size_t{0}, chunks.size(), [&](std::size_t c) { count(chunks[c]); });

    Totals totals;
    std::size_t lines = 0;
    for (Chunk& c : chunks) {
        c.firstLine = lines, c.firstPosition = totals.positions, c.firstNormal = totals.normals,
        c.firstTexcoord = totals.texcoords, c.firstTriangle = totals.triangles;
        lines += c.lines, totals.positions += c.positions, totals.normals += c.normals, totals.texcoords += c.texcoords,
            totals.triangles += c.triangles;
    }

    MeshGeometry mesh;
    mesh.positions.resize(totals.positions);
    mesh.normals.resize(totals.normals);
    mesh.texcoords.resize(totals.texcoords);
    mesh.indices.resize(3 * totals.triangles);
    MeshArray<std::uint32_t> cornerNormals(totals.normals > 0 ? 3 * totals.triangles : 0);
    MeshArray<std::uint32_t> cornerTexcoords(totals.texcoords > 0 ? 3 * totals.triangles : 0);
    const auto dataOrNull = [](auto& array) { return array.empty() ? nullptr : array.data(); };
    const Arrays out{mesh.positions.data(), mesh.normals.data(), mesh.texcoords.data(), mesh.indices.data(),
                     dataOrNull(cornerNormals), dataOrNull(cornerTexcoords)};
    tbb::parallel_for(std::size_t{0}, chunks.size(), [&](std::size_t c) { parse(chunks[c], totals, out); });

    // The first problem in the file: a malformed statement anywhere comes before an index out of
    // range. A normal index matters only when the mesh is smooth (every corner names one), a
    // texture coordinate index only when it is textured (likewise).
    for (const Chunk& c : chunks)
        if (c.syntax) failWith(path, *c.syntax);
    bool smooth = totals.normals > 0, textured = totals.texcoords > 0;
    for (const Chunk& c : chunks) smooth &= !c.cornerWithoutNormal, textured &= !c.cornerWithoutTexcoord;
    for (const Chunk& c : chunks) {
        const Failure* first = nullptr;
        for (const std::optional<Failure>* f : {&c.vertexRange, smooth ? &c.normalRange : nullptr, textured ? &c.texcoordRange : nullptr})
            if (f && *f && (!first || (*f)->line < first->line)) first = &**f;
        if (first) failWith(path, *first);
    }

    // Moved-from empty arrays, which let go of their memory (assigning `{}` would keep it).
    if (!smooth) cornerNormals = MeshArray<std::uint32_t>(), mesh.normals = MeshArray<Float3>();
    if (!textured) cornerTexcoords = MeshArray<std::uint32_t>(), mesh.texcoords = MeshArray<Float2>();
    if (smooth || textured) makeVertices(mesh, cornerNormals, cornerTexcoords);
    return mesh;
}

}  // namespace raycast
