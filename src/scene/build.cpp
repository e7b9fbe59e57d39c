#include "scene/build.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <optional>
#include <span>

#include <fmt/format.h>

#include "scene/block_reader.h"
#include "scene/limits.h"
#include "scene/load_mesh.h"
#include "scene/load_molecule.h"
#include "scene/suggest.h"

namespace raycast {
namespace {

// sin of the smallest angle between Up and the view direction that still gives a usable camera basis.
constexpr double minUpSine = 1e-6;

// The unit vector along v and |v|, or nullopt for a zero vector. Dividing by the largest
// component first keeps |v| from overflowing or underflowing for huge or tiny inputs; the
// division is per component because Vec3's `/` multiplies by 1/scale, which overflows for
// subnormal scales.
struct UnitAndLength {
    Vec3   unit;
    double length;
};
std::optional<UnitAndLength> unitVector(const Vec3& v) {
    double scale = maxComponent(abs(v));
    if (!(scale > 0)) return std::nullopt;
    Vec3 scaled{v.x / scale, v.y / scale, v.z / scale};
    double scaledLength = length(scaled);
    return UnitAndLength{scaled / scaledLength, scale * scaledLength};
}

std::string formatVec(const Vec3& v) { return fmt::format("{}, {}, {}", v.x, v.y, v.z); }

void checkPositive(const BlockReader& r, std::string_view key, double value) {
    if (!(value > 0)) r.fail(key, fmt::format("'{}' must be positive, found {}", key, value));
}

// Limits of scene/limits.h (docs/limits.md): the message names the limit.
void checkAtMost(const BlockReader& r, std::string_view key, int value, int limit, std::string_view name) {
    if (value > limit) r.fail(key, fmt::format("'{}' must be at most {} ({}), found {}", key, limit, name, value));
}

void checkNonNegative(const BlockReader& r, std::string_view key, double value) {
    if (value < 0) r.fail(key, fmt::format("'{}' must not be negative, found {}", key, value));
}

void checkNonNegative(const BlockReader& r, std::string_view key, const Colour& c) {
    if (c.x < 0 || c.y < 0 || c.z < 0)
        r.fail(key, fmt::format("'{}' must not be negative, found {}", key, formatVec(c)));
}

void checkBounds(const BlockReader& r, const Vec3& boundsMin, const Vec3& boundsMax) {
    for (int axis = 0; axis < 3; ++axis)
        if (boundsMin[axis] > boundsMax[axis])
            r.fail("BoundsMin", fmt::format("'BoundsMin' must not exceed 'BoundsMax' ({}: {} > {})", "xyz"[axis],
                                            boundsMin[axis], boundsMax[axis]));
}

// An object's `Material.Id`, kept until every Material block has been read.
struct MaterialUse {
    std::size_t    object;  // index into Scene::objects
    int            id;
    SourceLocation where;   // of the id, for "unknown material id"
};

class Builder {
public:
    Builder(const ast::Document& document, const std::string& baseDir) : document_(document), baseDir_(baseDir) {
        scene_.file = document.file;
    }

    Scene run() {
        for (const ast::Block& block : document_.blocks) dispatch(block);
        resolveMaterials();
        return std::move(scene_);
    }

private:
    using Handler = void (Builder::*)(BlockReader&);
    struct BlockType {
        std::string_view name;
        Handler          handler;  // null: a type of the contract that is not supported yet
    };

    void dispatch(const ast::Block& block) {
        static constexpr BlockType types[] = {
            {"Image", &Builder::image},       {"Camera", &Builder::camera},     {"Light", &Builder::light},
            {"Material", &Builder::material}, {"Plane", &Builder::plane},       {"Sphere", &Builder::sphere},
            {"Cylinder", &Builder::cylinder}, {"Triangle", &Builder::triangle}, {"Quadric", &Builder::quadric},
            {"Mesh", &Builder::mesh},         {"Blob", &Builder::blob},         {"Implicit", &Builder::implicit},
        };
        SourceLocation where{document_.file, block.pos.line, block.pos.column};
        auto type = std::find_if(std::begin(types), std::end(types),
                                 [&](const BlockType& t) { return t.name == block.type; });
        if (type == std::end(types)) {
            std::vector<std::string_view> names;
            for (const BlockType& t : types) names.push_back(t.name);
            std::string hint = didYouMean(block.type, names);
            if (hint.empty()) hint = fmt::format(" (known types: {})", fmt::join(names, ", "));
            throw Error(where, fmt::format("unknown block type '{}'{}", block.type, hint));
        }
        if (!type->handler) throw Error(where, fmt::format("'{}' blocks are not supported yet", block.type));
        BlockReader reader(block, document_.file);
        currentBlock_ = where;
        (this->*type->handler)(reader);
    }

    // Image and Camera describe the one picture: a second block is a mistake, not an override.
    void checkSingle(std::optional<SourceLocation>& first, const BlockReader& r, std::string_view type) {
        if (first)
            r.failAtBlock(fmt::format("only one {} block is allowed (the first is at {}:{})", type, first->line,
                                      first->column));
        first = r.location();
    }

    void image(BlockReader& r) {
        checkSingle(firstImage_, r, "Image");
        auto width = r.integer("Width");
        auto height = r.integer("Height");
        auto background = r.colour("Background");
        auto samples = r.integer("Samples");
        auto maxDepth = r.integer("MaxDepth");
        r.finish();
        ImageSettings& image = scene_.image;
        image.width = width.value_or(image.width);
        image.height = height.value_or(image.height);
        image.background = background.value_or(image.background);
        image.samples = samples.value_or(image.samples);
        image.maxDepth = maxDepth.value_or(image.maxDepth);
        checkPositive(r, "Width", image.width);
        checkPositive(r, "Height", image.height);
        checkNonNegative(r, "Background", image.background);
        checkPositive(r, "Samples", image.samples);
        checkNonNegative(r, "MaxDepth", image.maxDepth);
        checkAtMost(r, "Width", image.width, maxImageSide, "the image size limit");
        checkAtMost(r, "Height", image.height, maxImageSide, "the image size limit");
        checkAtMost(r, "Samples", image.samples, maxSamples, "the samples limit");
        checkAtMost(r, "MaxDepth", image.maxDepth, maxReflectionDepth, "the reflection depth limit");
        if (std::string problem = imageSizeProblem(image); !problem.empty()) r.failAtBlock(problem);
    }

    void camera(BlockReader& r) {
        checkSingle(firstCamera_, r, "Camera");
        auto position = r.vec3("Position");
        auto lookAt = r.vec3("LookAt");
        auto up = r.vec3("Up");
        auto fov = r.number("FieldOfView");
        r.finish();
        CameraSettings& camera = scene_.camera;
        camera.position = position.value_or(Vec3{0, 0, 0});
        camera.lookAt = lookAt.value_or(camera.position + Vec3{0, 0, -1});
        camera.up = up.value_or(Vec3{0, 1, 0});
        camera.fovY = fov.value_or(60);
        if (!(camera.fovY > 0 && camera.fovY < 180))
            r.fail("FieldOfView",
                   fmt::format("'FieldOfView' must be greater than 0 and less than 180 degrees, found {}", camera.fovY));
        auto view = unitVector(camera.lookAt - camera.position);
        if (!view) r.fail("LookAt", "'LookAt' must differ from 'Position'");
        auto upUnit = unitVector(camera.up);
        if (!upUnit) r.fail("Up", "'Up' must not be zero-length");
        if (length(cross(view->unit, upUnit->unit)) < minUpSine) {
            if (!up)
                r.failAtBlock("the default 'Up' (0, 1, 0) is parallel to the view direction; give an 'Up'");
            r.fail("Up", "'Up' must not be parallel to the view direction (from 'Position' to 'LookAt')");
        }
    }

    void light(BlockReader& r) {
        auto position = r.vec3("Position");
        auto direction = r.vec3("Direction");
        auto intensity = r.colour("Intensity");
        r.finish();
        if (position && direction)
            r.fail("Direction", "a Light takes 'Position' (point light) or 'Direction' (directional light), not both");
        if (!position && !direction)
            r.failAtBlock("a Light needs 'Position' (point light) or 'Direction' (directional light)");
        Light light;
        if (position) {
            light.kind = Light::Kind::Point;
            light.position = *position;
        } else {
            auto unit = unitVector(*direction);
            if (!unit) r.fail("Direction", "'Direction' must not be zero-length");
            light.kind = Light::Kind::Directional;
            light.direction = unit->unit;
        }
        light.intensity = intensity.value_or(light.intensity);
        checkNonNegative(r, "Intensity", light.intensity);
        if (scene_.lights.size() == maxLights)
            r.failAtBlock(fmt::format("too many lights: the limit is {} Light blocks", maxLights));
        scene_.lights.push_back(light);
    }

    void material(BlockReader& r) {
        auto id = r.integer("Id");
        auto diffuse = r.colour("Diffuse");
        auto ambient = r.colour("Ambient");
        auto specular = r.colour("Specular");
        auto shininess = r.number("Shininess");
        auto reflection = r.number("Reflection");
        r.finish();
        Material m;
        m.id = r.require(id, "Id");
        checkNonNegative(r, "Id", m.id);
        SourceLocation idAt = r.locationOf("Id");
        auto [first, inserted] = materialIds_.emplace(m.id, MaterialSlot{scene_.materials.size(), idAt});
        if (!inserted)
            r.fail("Id", fmt::format("material id {} given twice (first at {}:{})", m.id, first->second.where.line,
                                     first->second.where.column));
        m.diffuse = diffuse.value_or(m.diffuse);
        m.ambient = ambient.value_or(m.ambient);
        m.specular = specular.value_or(m.specular);
        m.shininess = shininess.value_or(m.shininess);
        m.reflection = reflection.value_or(m.reflection);
        checkNonNegative(r, "Diffuse", m.diffuse);
        checkNonNegative(r, "Ambient", m.ambient);
        checkNonNegative(r, "Specular", m.specular);
        checkNonNegative(r, "Shininess", m.shininess);
        if (!(m.reflection >= 0 && m.reflection <= 1))
            r.fail("Reflection", fmt::format("'Reflection' must be between 0 and 1, found {}", m.reflection));
        scene_.materials.push_back(m);
    }

    // Every object block reads its `Material.Id` with this, before BlockReader::finish().
    std::optional<MaterialUse> materialUse(BlockReader& r) {
        auto id = r.integer("Material.Id");
        if (!id) return std::nullopt;
        return MaterialUse{scene_.objects.size(), *id, r.locationOf("Material.Id")};
    }

    template <class Shape>
    void addObject(ShapeKind kind, std::vector<Shape>& shapes, const Shape& shape, std::optional<MaterialUse> use) {
        if (scene_.objects.size() == maxObjects)
            throw Error(currentBlock_, fmt::format("too many objects: the limit is {} objects in a scene", maxObjects));
        scene_.objects.push_back(Object{ShapeRef{kind, static_cast<std::uint32_t>(shapes.size())}, 0});
        shapes.push_back(shape);
        if (use) materialUses_.push_back(std::move(*use));
    }

    void plane(BlockReader& r) {
        auto normal = r.vec3("Normal");
        auto distance = r.number("Distance");
        auto use = materialUse(r);
        r.finish();
        auto unit = unitVector(r.require(normal, "Normal"));
        if (!unit) r.fail("Normal", "'Normal' must not be zero-length");
        // n . x + d = 0 keeps its solutions when both sides are divided by |n|.
        addObject(ShapeKind::Plane, scene_.planes, Plane{unit->unit, distance.value_or(0) / unit->length}, use);
    }

    void sphere(BlockReader& r) {
        auto centre = r.vec3("Center");
        auto radius = r.number("Radius");
        auto use = materialUse(r);
        r.finish();
        Sphere sphere{r.require(centre, "Center"), r.require(radius, "Radius")};
        checkPositive(r, "Radius", sphere.radius);
        addObject(ShapeKind::Sphere, scene_.spheres, sphere, use);
    }

    void cylinder(BlockReader& r) {
        auto start = r.vec3("Start");
        auto end = r.vec3("End");
        auto radius = r.number("Radius");
        auto capped = r.boolean("Capped");
        auto use = materialUse(r);
        r.finish();
        Cylinder cylinder{r.require(start, "Start"), r.require(end, "End"), r.require(radius, "Radius"),
                          capped.value_or(true)};
        if (cylinder.start == cylinder.end) r.fail("End", "'End' must differ from 'Start'");
        checkPositive(r, "Radius", cylinder.radius);
        addObject(ShapeKind::Cylinder, scene_.cylinders, cylinder, use);
    }

    void triangle(BlockReader& r) {
        auto v0 = r.vec3("V0");
        auto v1 = r.vec3("V1");
        auto v2 = r.vec3("V2");
        auto use = materialUse(r);
        r.finish();
        Triangle triangle{r.require(v0, "V0"), r.require(v1, "V1"), r.require(v2, "V2")};
        // Zero area relative to the edge lengths (|e1 x e2| = |e1| |e2| sin angle), so the
        // test does not depend on the scene's scale.
        auto e1 = unitVector(triangle.v1 - triangle.v0);
        auto e2 = unitVector(triangle.v2 - triangle.v0);
        if (!e1 || !e2 || length(cross(e1->unit, e2->unit)) < 1e-12)
            r.failAtBlock("triangle has zero area ('V0', 'V1' and 'V2' lie on one line)");
        addObject(ShapeKind::Triangle, scene_.triangles, triangle, use);
    }

    void quadric(BlockReader& r) {
        auto coefficients = r.numbers("Coefficients", 10);
        auto boundsMin = r.vec3("BoundsMin");
        auto boundsMax = r.vec3("BoundsMax");
        auto use = materialUse(r);
        r.finish();
        const std::vector<double>& k = r.require(coefficients, "Coefficients");
        if (std::all_of(k.begin(), k.end(), [](double x) { return x == 0; }))
            r.fail("Coefficients", "'Coefficients' must not all be zero");
        Quadric quadric{k[0], k[1], k[2], k[3], k[4], k[5], k[6], k[7], k[8], k[9], false, Aabb{}};
        if (boundsMin.has_value() != boundsMax.has_value()) {
            std::string_view given = boundsMin ? "BoundsMin" : "BoundsMax";
            std::string_view other = boundsMin ? "BoundsMax" : "BoundsMin";
            r.fail(given, fmt::format("'{}' needs '{}' too", given, other));
        }
        if (boundsMin) {
            checkBounds(r, *boundsMin, *boundsMax);
            quadric.clipped = true;
            quadric.box = Aabb{*boundsMin, *boundsMax};
        }
        addObject(ShapeKind::Quadric, scene_.quadrics, quadric, use);
    }

    // A triangle mesh file placed by scale, rotation (degrees about x, then y, then z) and
    // translation (docs/meshes.md). Blocks naming one file share its triangles and their BVH.
    void mesh(BlockReader& r) {
        auto file = r.string("File");
        auto scale = r.scalarOrVec3("Scale");
        auto rotate = r.vec3("Rotate");
        auto translate = r.vec3("Translate");
        auto use = materialUse(r);
        r.finish();
        std::filesystem::path path(r.require(file, "File"));
        if (path.is_relative()) path = std::filesystem::path(baseDir_) / path;
        const std::string name = path.lexically_normal().string();
        const Vec3 s = scale.value_or(Vec3{1, 1, 1});
        if (s.x == 0 || s.y == 0 || s.z == 0) r.fail("Scale", fmt::format("'Scale' must not be zero, found {}", formatVec(s)));
        auto [known, inserted] = meshIndex_.emplace(name, static_cast<std::uint32_t>(scene_.meshData.size()));
        if (inserted) {
            if (!std::filesystem::is_regular_file(path)) r.fail("File", fmt::format("mesh file '{}' not found", name));
            MeshGeometry geometry = loadMeshFile(name);  // errors name the mesh file and its line or byte
            if (geometry.triangleCount() == 0) r.fail("File", fmt::format("mesh file '{}' has no triangles", name));
            scene_.meshData.emplace_back(name, std::move(geometry));
            scene_.inputs.push_back(name);
        }
        const Affine worldFromObject = scaleRotateTranslate(s, rotate.value_or(Vec3{}), translate.value_or(Vec3{}));
        addObject(ShapeKind::Mesh, scene_.meshes, placeMesh(scene_.meshData[known->second], known->second, worldFromObject), use);
    }

    // Gaussian terms from nested Atom blocks and/or a molecule file (docs/implicit-surfaces.md).
    void blob(BlockReader& r) {
        static constexpr std::string_view colourWords[] = {"ByElement", "ByChain", "ByResidue", "Material"};
        auto threshold = r.number("Threshold");
        auto file = r.string("File");
        auto colour = r.word("Colour", colourWords);
        auto waters = r.boolean("Waters");
        auto hydrogens = r.boolean("Hydrogens");
        auto use = materialUse(r);
        auto atoms = r.children("Atom");
        r.finish();
        const double T = r.require(threshold, "Threshold");
        checkPositive(r, "Threshold", T);
        const AtomColouring colouring = colour == "ByElement" ? AtomColouring::ByElement
                                        : colour == "ByChain" ? AtomColouring::ByChain
                                        : colour == "ByResidue" ? AtomColouring::ByResidue
                                                                : AtomColouring::Material;
        if (!file && (waters || hydrogens)) {
            const std::string_view key = waters ? "Waters" : "Hydrogens";
            r.fail(key, fmt::format("'{}' selects atoms of a 'File'; this Blob has none", key));
        }
        std::vector<BlobTerm> terms;
        for (const ast::Block* atom : atoms) terms.push_back(blobAtom(BlockReader(*atom, document_.file)));
        if (file) {
            if (!(T < 1)) r.fail("Threshold", fmt::format("'Threshold' must be below 1 with 'File' (each atom has strength 1), found {}", T));
            std::filesystem::path path(*file);
            if (path.is_relative()) path = std::filesystem::path(baseDir_) / path;
            const MoleculeSelection selection{waters.value_or(true), hydrogens.value_or(true)};
            const Molecule molecule = loadMolecule(path.string(), path.lexically_normal().string(), selection);
            if (!molecule.hasResidues) {
                if (waters) r.fail("Waters", "'Waters' needs a file with residues (.pdb or .cif); an .xyz file has none");
                if (colouring == AtomColouring::ByChain || colouring == AtomColouring::ByResidue)
                    r.fail("Colour", fmt::format("'Colour = {}' needs a file with chains and residues (.pdb or .cif); an "
                                                 ".xyz file has none",
                                                 *colour));
            }
            for (const MoleculeAtom& atom : molecule.atoms) terms.push_back(atomTerm(atom, T, colouring));
            scene_.inputs.push_back(path.string());
        }
        if (terms.empty()) r.failAtBlock("a Blob needs 'Atom' blocks or a 'File'");
        addObject(ShapeKind::Blob, scene_.blobs, makeBlob(terms, T, colouring != AtomColouring::Material), use);
    }

    BlobTerm blobAtom(BlockReader&& r) {
        auto centre = r.vec3("Center");
        auto strength = r.number("Strength");
        auto sigma = r.scalarOrVec3("Sigma");
        r.finish();
        BlobTerm term{r.require(centre, "Center"), r.require(sigma, "Sigma"), strength.value_or(1.0)};
        if (!(term.sigma.x > 0 && term.sigma.y > 0 && term.sigma.z > 0))
            r.fail("Sigma", fmt::format("'Sigma' must be positive, found {}", formatVec(term.sigma)));
        if (term.strength == 0) r.fail("Strength", "'Strength' must not be zero");
        return term;
    }

    void implicit(BlockReader& r) {
        auto function = r.string("Function");
        auto boundsMin = r.vec3("BoundsMin");
        auto boundsMax = r.vec3("BoundsMax");
        auto use = materialUse(r);
        r.finish();
        const std::string& text = r.require(function, "Function");
        const Aabb box{r.require(boundsMin, "BoundsMin"), r.require(boundsMax, "BoundsMax")};
        checkBounds(r, box.lo, box.hi);
        SourceLocation start = r.locationOf("Function");
        start.column += 1;  // the string's first character, past the opening quote
        addObject(ShapeKind::Implicit, scene_.implicits, Implicit{compileExpression(text, start), box}, use);
    }

    // Known ids to list after "unknown material id": all of them, or the nearest few.
    std::string knownIds(int id) const {
        if (materialIds_.empty()) return "the scene has no Material blocks";
        constexpr std::size_t shown = 8;
        std::vector<int> ids;
        for (const auto& entry : materialIds_) ids.push_back(entry.first);
        if (ids.size() <= shown) return fmt::format("known ids: {}", fmt::join(ids, ", "));
        std::stable_sort(ids.begin(), ids.end(), [id](int a, int b) {
            return std::abs(static_cast<long long>(a) - id) < std::abs(static_cast<long long>(b) - id);
        });
        ids.resize(shown);
        std::sort(ids.begin(), ids.end());
        return fmt::format("nearest known ids: {}", fmt::join(ids, ", "));
    }

    void resolveMaterials() {
        for (const MaterialUse& use : materialUses_) {
            auto found = materialIds_.find(use.id);
            if (found == materialIds_.end())
                throw Error(use.where, fmt::format("unknown material id {} ({})", use.id, knownIds(use.id)));
            scene_.objects[use.object].material = static_cast<std::uint32_t>(found->second.index);
        }
    }

    struct MaterialSlot {
        std::size_t    index;  // into Scene::materials
        SourceLocation where;  // of the Id value
    };

    const ast::Document&        document_;
    SourceLocation              currentBlock_;  // of the top-level block being built
    std::string                 baseDir_;   // resolves relative File paths
    Scene                       scene_;
    std::optional<SourceLocation> firstImage_, firstCamera_;
    std::map<int, MaterialSlot> materialIds_;  // ordered, so messages list ids in order
    std::map<std::string, std::uint32_t> meshIndex_;  // mesh file -> index into Scene::meshData
    std::vector<MaterialUse>    materialUses_;
};

}  // namespace

Scene buildScene(const ast::Document& document, const std::string& baseDir) { return Builder(document, baseDir).run(); }

}  // namespace raycast
