// Wavefront OBJ, hand-written rather than tinyobjloader (Debian's libtinyobjloader-dev): that
// parser runs on one thread, keeps a 12-byte index triple per corner and three arrays per face
// beside the text until the caller copies them out, and reads indices with atoi and numbers by
// an approximate conversion that turns malformed text into 0, so the loader had to check every
// statement in a pass of its own. On a 4.8M-triangle file that was most of the load time and
// twice the final mesh in memory (docs/meshes.md, "Loading"). This one reads the mapped file in
// chunks of whole lines on oneTBB's threads, twice: the first pass counts each chunk's vertices,
// normals, triangles and lines, so that the second parses every chunk straight into its place in
// the final arrays, with relative indices and line numbers known from the counts before it.
//
// What is read: `v x y z` (anything after the three numbers, a w or a colour, is ignored),
// `vn x y z` and `f` with corners `v`, `v/vt`, `v//vn` or `v/vt/vn` (negative indices count back
// from the last vertex or normal defined so far). Other statements are skipped. A line ends at
// '\n', '\r\n' or a lone '\r' (old Mac files); `#` starts a comment.
#include "scene/load_obj.h"

#include <immintrin.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <bit>
#include <charconv>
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

enum class Statement { Vertex, Normal, Face, Other };

Statement statementOf(std::string_view keyword) {
    if (keyword == "v") return Statement::Vertex;
    if (keyword == "vn") return Statement::Normal;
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
// `normal` is 0 when the corner names none.
bool parseCorner(std::string_view corner, int& vertex, int& normal) {
    const char* p = corner.data();
    const char* const end = p + corner.size();
    normal = 0;
    if (!index(p, end, vertex)) return false;
    if (p == end) return true;                             // v
    int texture = 0;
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
// since whether a normal index matters is known only once every chunk is read.
struct Chunk {
    std::string_view text;
    std::size_t lines = 0, positions = 0, normals = 0, triangles = 0;
    // Where the chunk's counts start in the whole file (prefix sums of the counts above).
    std::size_t firstLine = 0, firstPosition = 0, firstNormal = 0, firstTriangle = 0;
    bool cornerWithoutNormal = false;      // a corner names no normal, or one before the first
    std::optional<Failure> syntax;         // the chunk's first malformed statement
    std::optional<Failure> vertexRange;    // its first vertex index out of range
    std::optional<Failure> indexRange;     // its first vertex or normal index out of range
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
    std::size_t positions = 0, normals = 0, triangles = 0;
};

// Parses a chunk into the arrays, sized by the first pass: positions, normals (when the file has
// any), the fans' position indices and, when the file has normals, each corner's normal index.
struct Arrays {
    Float3* positions;
    Float3* normals;
    std::uint32_t* indices;
    std::uint32_t* cornerNormals;
};

void parse(Chunk& chunk, const Totals& totals, const Arrays& out) {
    std::size_t positions = chunk.firstPosition, normals = chunk.firstNormal;
    std::uint32_t* indices = out.indices + 3 * chunk.firstTriangle;
    std::uint32_t* cornerNormals = out.cornerNormals ? out.cornerNormals + 3 * chunk.firstTriangle : nullptr;
    std::uint32_t faceVertices[3], faceNormals[3];  // the fan's first corner and the one before
    forEachLine(chunk.text, [&](std::string_view line, std::size_t number) {
        const int at = static_cast<int>(chunk.firstLine + number);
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
            case Statement::Other: return true;
            case Statement::Face: break;
        }
        int corners = 0;
        while (words.next(word)) {
            int v = 0, n = 0;
            if (!parseCorner(word, v, n))
                return fail(fmt::format("expected a face corner 'v', 'v/vt', 'v//vn' or 'v/vt/vn' of nonzero integer indices, found '{}'", word));
            const std::int64_t vertex = zeroBased(v, positions);
            const std::int64_t normal = n == 0 ? -1 : zeroBased(n, normals);
            if ((vertex < 0 || static_cast<std::size_t>(vertex) >= totals.positions) && !chunk.vertexRange) {
                chunk.vertexRange = Failure{at, fmt::format("vertex index {} is out of range (the file has {} vertices)", vertex + 1, totals.positions)};
                if (!chunk.indexRange) chunk.indexRange = chunk.vertexRange;
            }
            if (normal < 0) chunk.cornerWithoutNormal = true;
            else if (static_cast<std::size_t>(normal) >= totals.normals && !chunk.indexRange)
                chunk.indexRange = Failure{at, fmt::format("normal index {} is out of range (the file has {} normals)", normal + 1, totals.normals)};
            const std::uint32_t vi = static_cast<std::uint32_t>(vertex), ni = static_cast<std::uint32_t>(normal);
            // The fan (c0, c1, c2), (c0, c2, c3), ...
            if (corners < 2) {
                faceVertices[corners] = vi;
                faceNormals[corners] = ni;
            } else {
                indices[0] = faceVertices[0], indices[1] = faceVertices[1], indices[2] = vi;
                indices += 3;
                if (cornerNormals) {
                    cornerNormals[0] = faceNormals[0], cornerNormals[1] = faceNormals[1], cornerNormals[2] = ni;
                    cornerNormals += 3;
                }
                faceVertices[1] = vi;
                faceNormals[1] = ni;
            }
            ++corners;
        }
        if (corners < 3) return fail(fmt::format("a face needs at least 3 vertex indices, found {}", corners));
        return true;
    });
}

// Smooth shading: each distinct (position, normal) pair of the corners becomes one vertex, in the
// order the corners first name it, and the indices are renumbered to those vertices. Most files
// give a position one normal: a table per position holds the first pair, a hash map the others.
void makeSmoothVertices(MeshArray<Float3>& positions, MeshArray<Float3>& normals, MeshArray<std::uint32_t>& indices,
                        const MeshArray<std::uint32_t>& cornerNormals) {
    MeshArray<Float3> vertexPositions, vertexNormals;
    vertexPositions.reserve(positions.size());
    vertexNormals.reserve(positions.size());
    std::vector<std::uint32_t> firstNormal(positions.size(), none), firstVertex(positions.size());
    std::unordered_map<std::uint64_t, std::uint32_t> others;  // (position, normal) -> vertex
    auto add = [&](std::uint32_t p, std::uint32_t n) {
        vertexPositions.push_back(positions[p]);
        vertexNormals.push_back(normals[n]);
        return static_cast<std::uint32_t>(vertexPositions.size() - 1);
    };
    for (std::size_t i = 0; i < indices.size(); ++i) {
        const std::uint32_t p = indices[i], n = cornerNormals[i];
        if (firstNormal[p] == none) {
            firstNormal[p] = n;
            firstVertex[p] = add(p, n);
            indices[i] = firstVertex[p];
        } else if (firstNormal[p] == n) {
            indices[i] = firstVertex[p];
        } else {
            const auto [it, inserted] = others.try_emplace(std::uint64_t{p} << 32 | n, 0);
            if (inserted) it->second = add(p, n);
            indices[i] = it->second;
        }
    }
    positions = std::move(vertexPositions);
    normals = std::move(vertexNormals);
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
        c.firstLine = lines, c.firstPosition = totals.positions, c.firstNormal = totals.normals, c.firstTriangle = totals.triangles;
        lines += c.lines, totals.positions += c.positions, totals.normals += c.normals, totals.triangles += c.triangles;
    }

    MeshGeometry mesh;
    mesh.positions.resize(totals.positions);
    mesh.normals.resize(totals.normals);
    mesh.indices.resize(3 * totals.triangles);
    MeshArray<std::uint32_t> cornerNormals(totals.normals > 0 ? 3 * totals.triangles : 0);
    const Arrays out{mesh.positions.data(), mesh.normals.data(), mesh.indices.data(),
                     cornerNormals.empty() ? nullptr : cornerNormals.data()};
    tbb::parallel_for(std::size_t{0}, chunks.size(), [&](std::size_t c) { parse(chunks[c], totals, out); });

    // The first problem in the file: a malformed statement anywhere comes before an index out of
    // range. A normal index matters only when the mesh is smooth: when every corner names one.
    for (const Chunk& c : chunks)
        if (c.syntax) failWith(path, *c.syntax);
    bool smooth = totals.normals > 0;
    for (const Chunk& c : chunks) smooth &= !c.cornerWithoutNormal;
    for (const Chunk& c : chunks)
        if (const std::optional<Failure>& f = smooth ? c.indexRange : c.vertexRange) failWith(path, *f);

    if (smooth) makeSmoothVertices(mesh.positions, mesh.normals, mesh.indices, cornerNormals);
    else mesh.normals = {};
    return mesh;
}

}  // namespace raycast
