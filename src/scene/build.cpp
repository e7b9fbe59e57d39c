#include "scene/build.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <optional>

#include <fmt/format.h>
#include <tbb/info.h>

#include "scene/animation.h"
#include "scene/block_checks.h"
#include "scene/block_reader.h"
#include "scene/limits.h"
#include "scene/load_texture.h"
#include "scene/parser.h"
#include "scene/scene_chunks.h"
#include "scene/shape_block.h"
#include "core/suggest.h"

namespace raycast {
namespace {

// An object's `Material.Id`, kept until every Material block has been read.
struct MaterialUse {
    static constexpr std::uint32_t wholeObject = ~0u;

    std::size_t    object;  // index into Scene::objects
    int            id;
    TextPos        where;   // of the id in the scene file, for "unknown material id"
    std::uint32_t  part = wholeObject;  // a part of the object's surface (ShapeBlock::PartMaterial)
};

class Builder {
public:
    Builder(std::string_view text, const std::string& fileName, const std::string& baseDir, MemoryBudget& memory)
        : text_(text), parser_(text, fileName), file_(fileName),
          blocksInText_(static_cast<std::size_t>(std::count(text.begin(), text.end(), '{'))), baseDir_(baseDir),
          memory_(memory) {
        scene_.file = fileName;
    }

    // Each top-level block becomes scene data as soon as it is parsed; with `threads` > 1 and a
    // text of more than one chunk, other threads read the object blocks of later chunks
    // meanwhile (scene/scene_chunks.h).
    Scene run(int threads, std::size_t minChunkBytes) {
        if (threads > 1 && text_.size() >= 2 * minChunkBytes) {
            SceneChunks chunks(text_, file_, threads, minChunkBytes);
            readInChunks(chunks);
        } else {
            while (const ast::Block* block = parser_.next()) dispatch(*block);
        }
        resolveMaterials();
        resolveTrajectories();
        resolveKeyframes();
        return std::move(scene_);
    }

private:
    // The builder reads the text in order as with one thread, but wherever its reading arrives
    // at a chunk that a helper has read, it takes the helper's objects instead of reading them,
    // and reads only the blocks the helper left to it.
    void readInChunks(SceneChunks& chunks) {
        std::size_t later = 1;  // the first chunk whose start the reading has not passed
        for (;;) {
            const std::size_t at = parser_.nextOffset();
            while (later < chunks.size() && chunks.startOf(later) < at) ++later;
            if (later < chunks.size() && chunks.startOf(later) == at && !chunks.takeOver(later)) {
                appendChunk(chunks.await(later));
                chunks.release(later);
                ++later;  // read on from where the chunk's reading stopped, even at its start
                continue;
            }
            const ast::Block* block = parser_.next();
            if (!block) return;
            dispatch(*block);
        }
    }

    // A chunk's runs of objects, and the blocks between them, as reading them would add them;
    // then the reading goes on where the chunk's stopped. A run that would pass a limit is read
    // again (block by block, so that the refusal is the one-thread reading's).
    void appendChunk(const SceneChunk& chunk) {
        ChunkCounts from;
        for (const ChunkRun& run : chunk.runs) {
            if (!append(chunk, from, run.end)) {
                parser_.seek(run.begin.offset, run.begin.line);
                return;
            }
            from = run.end;
            if (!run.toBuilder) {
                parser_.seek(run.stop.offset, run.stop.line);
                return;
            }
            parser_.seek(run.stop.offset, run.stop.line);
            if (const ast::Block* block = parser_.next()) dispatch(*block);
        }
    }

    // The chunk's objects from `from` to `to`, with the checks object() makes for each (false,
    // and nothing added, when one of them would fail).
    bool append(const SceneChunk& chunk, const ChunkCounts& from, const ChunkCounts& to) {
        const std::size_t count = to.objects - from.objects;
        if (count == 0) return true;
        if (scene_.objects.size() + count > maxObjects) return false;
        std::uint64_t bytes = 0;
        std::array<std::uint32_t, shapeKindCount> shift{};  // chunk index -> scene index, per kind
        forEachShapeType([&]<class Shape>(std::type_identity<Shape>) {
            const auto k = static_cast<std::size_t>(ShapeTraits<Shape>::kind);
            bytes += (to.shapes[k] - from.shapes[k]) * estimatedObjectBytes(sizeof(Shape));
        });
        if (!memory_.reserve(bytes)) return false;
        forEachShapeType([&]<class Shape>(std::type_identity<Shape>) {
            const auto k = static_cast<std::size_t>(ShapeTraits<Shape>::kind);
            if (to.shapes[k] == from.shapes[k]) return;
            std::vector<Shape>& shapes = scene_.of<Shape>();
            const std::vector<Shape>& read = chunk.shapes.of<Shape>();
            makeRoom(shapes, to.shapes[k] - from.shapes[k]);
            shift[k] = static_cast<std::uint32_t>(shapes.size()) - from.shapes[k];
            shapes.insert(shapes.end(), read.begin() + from.shapes[k], read.begin() + to.shapes[k]);
        });
        const auto transformShift = static_cast<std::uint32_t>(scene_.transforms.size() - from.transforms);
        scene_.transforms.insert(scene_.transforms.end(), chunk.transforms.begin() + static_cast<std::ptrdiff_t>(from.transforms),
                                 chunk.transforms.begin() + static_cast<std::ptrdiff_t>(to.transforms));
        makeRoom(scene_.objects, count);
        // The same material id a line, as exports write it: one map search for a run of them.
        constexpr std::uint32_t unknown = ~0u;
        int                     lastId = 0;
        std::uint32_t           lastMaterial = unknown;
        bool                    looked = false;
        for (std::size_t i = from.objects; i < to.objects; ++i) {
            const ChunkObject& read = chunk.objects[i];
            const auto k = static_cast<std::size_t>(read.shape.kind);
            Object object{ShapeRef{read.shape.kind, read.shape.index + shift[k]}, 0};
            if (read.transform != Object::untransformed) object.transform = read.transform + transformShift;
            if (read.materialAt.line != 0) {
                if (!looked || lastId != read.materialId) {
                    looked = true;
                    lastId = read.materialId;
                    const auto known = materialIds_.find(read.materialId);
                    lastMaterial = known != materialIds_.end() ? static_cast<std::uint32_t>(known->second.index) : unknown;
                }
                if (lastMaterial != unknown)
                    object.material = lastMaterial;
                else
                    materialUses_.push_back({scene_.objects.size(), read.materialId, read.materialAt});
            }
            scene_.objects.push_back(object);
        }
        blocksRead_ += count;
        return true;
    }

    using Handler = void (Builder::*)(BlockReader&);
    struct BlockType {
        std::string_view name;
        Handler          handler;  // null: a type of the contract that is not supported yet
    };

    static std::vector<BlockType> blockTypes() {
        std::vector<BlockType> types = {
            {"Image", &Builder::image},
            {"Camera", &Builder::camera},
            {"Light", &Builder::light},
            {"Material", &Builder::material},
            {"Animation", &Builder::animation},
            {"Keyframe", &Builder::keyframe},
        };
        // The object blocks: each kind's (geometry/registry.h, blockNames).
#define RAYCAST_OBJECT_BLOCK(Kind, Type, array, gpu) \
    for (std::string_view name : blockNames<Type>()) types.push_back({name, &Builder::object<Type, &read##Kind##Block>});
        RAYCAST_SHAPES(RAYCAST_OBJECT_BLOCK)
#undef RAYCAST_OBJECT_BLOCK
        return types;
    }

    void dispatch(const ast::Block& block) {
        static const std::vector<BlockType> types = blockTypes();
        const auto where = [&] { return SourceLocation{file_, block.pos.line, block.pos.column}; };
        auto type = std::find_if(std::begin(types), std::end(types),
                                 [&](const BlockType& t) { return t.name == block.type; });
        if (type == std::end(types)) {
            std::vector<std::string_view> names;
            for (const BlockType& t : types) names.push_back(t.name);
            std::string hint = didYouMean(block.type, names);
            if (hint.empty()) hint = fmt::format(" (known types: {})", fmt::join(names, ", "));
            throw Error(where(), fmt::format("unknown block type '{}'{}", block.type, hint));
        }
        if (!type->handler) throw Error(where(), fmt::format("'{}' blocks are not supported yet", block.type));
        BlockReader reader(block, file_);
        ++blocksRead_;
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
        auto aperture = r.number("Aperture");
        auto focalDistance = r.number("FocalDistance");
        r.finish();
        CameraSettings& camera = scene_.camera;
        camera.position = position.value_or(Vec3{0, 0, 0});
        camera.lookAt = lookAt.value_or(camera.position + Vec3{0, 0, -1});
        camera.up = up.value_or(Vec3{0, 1, 0});
        camera.fovY = fov.value_or(60);
        std::string key;
        if (const std::string problem = cameraProblem(camera, &key); !problem.empty()) {
            if (key == "Up" && !up && unitVector(camera.up))
                r.failAtBlock("the default 'Up' (0, 1, 0) is parallel to the view direction; give an 'Up'");
            r.fail(key, problem);
        }
        camera.aperture = aperture.value_or(0);
        checkNonNegative(r, "Aperture", camera.aperture);
        if (focalDistance) {
            camera.focalDistance = *focalDistance;
            checkPositive(r, "FocalDistance", camera.focalDistance);
        }
    }

    void animation(BlockReader& r) {
        checkSingle(firstAnimation_, r, "Animation");
        auto frames = r.integer("Frames");
        auto orbit = r.number("Orbit");
        r.finish();
        AnimationSettings& animation = scene_.animation;
        framesGiven_ = frames.has_value();
        animation.frames = frames.value_or(animation.frames);
        animation.orbit = orbit.value_or(animation.orbit);
        checkPositive(r, "Frames", animation.frames);
        checkAtMost(r, "Frames", animation.frames, maxFrames, "the frames limit");
    }

    // A molecule file holding a trajectory numbers the frames unless the Animation block does
    // (frame k shows model k). A trajectory's blob moves and so must be an object of its own: a
    // CSG node's box is its operands' boxes, computed once.
    void resolveTrajectories() {
        if (scene_.trajectories.empty()) return;
        for (const BlobTrajectory& t : scene_.trajectories) {
            const bool object = std::any_of(scene_.objects.begin(), scene_.objects.end(), [&](const Object& o) {
                return o.shape.kind == ShapeKind::Blob && o.shape.index == t.blob;
            });
            if (!object)
                throw Error(t.where, "a Blob whose file holds a trajectory (several models) cannot be a CSG operand");
        }
        const BlobTrajectory& first = scene_.trajectories.front();
        if (framesGiven_) return;
        if (first.models() > static_cast<std::size_t>(maxFrames))
            throw Error(first.where, fmt::format("the file holds {} models, more than the frames limit of {}",
                                                 first.models(), maxFrames));
        scene_.animation.frames = static_cast<int>(first.models());
    }

    // Kept until every block has been read: the Animation block, which numbers the frames, may
    // come after its keyframes.
    void keyframe(BlockReader& r) {
        auto frame = r.integer("Frame");
        auto position = r.vec3("Camera.Position");
        auto lookAt = r.vec3("Camera.LookAt");
        auto up = r.vec3("Camera.Up");
        auto fov = r.number("Camera.FieldOfView");
        r.finish();
        const int at = r.require(frame, "Frame");
        checkNonNegative(r, "Frame", at);
        if (!position && !lookAt && !up && !fov)
            r.failAtBlock("a Keyframe sets at least one of Camera.Position, Camera.LookAt, Camera.Up, "
                          "Camera.FieldOfView");
        if (fov)
            if (std::string problem = fieldOfViewProblem(*fov, "Camera.FieldOfView"); !problem.empty())
                r.fail("Camera.FieldOfView", problem);
        keyframes_.push_back({at, r.locationOf("Frame"), position, lookAt, up, fov});
    }

    // Each key's keyframes in order of frame; every frame's camera checked, since a key
    // interpolated between two good cameras may pass through a bad one (Position through LookAt).
    void resolveKeyframes() {
        AnimationSettings& animation = scene_.animation;
        std::stable_sort(keyframes_.begin(), keyframes_.end(),
                         [](const KeyframeBlock& a, const KeyframeBlock& b) { return a.frame < b.frame; });
        for (std::size_t i = 0; i < keyframes_.size(); ++i) {
            const KeyframeBlock& k = keyframes_[i];
            if (k.frame >= animation.frames)
                throw Error(k.where, fmt::format("keyframe for frame {}, but the animation has {} frame{} (0 to {})",
                                                 k.frame, animation.frames, animation.frames == 1 ? "" : "s",
                                                 animation.frames - 1));
            if (i > 0 && keyframes_[i - 1].frame == k.frame)
                throw Error(k.where, fmt::format("a second Keyframe for frame {} (the first is at {}:{})", k.frame,
                                                 keyframes_[i - 1].where.line, keyframes_[i - 1].where.column));
            CameraKeys& keys = animation.keys;
            if (k.position) keys.position.push_back({k.frame, *k.position});
            if (k.lookAt) keys.lookAt.push_back({k.frame, *k.lookAt});
            if (k.up) keys.up.push_back({k.frame, *k.up});
            if (k.fovY) keys.fovY.push_back({k.frame, *k.fovY});
        }
        if (keyframes_.empty()) return;  // the orbit alone keeps the camera's angle to Up
        for (int frame = 0; frame < animation.frames; ++frame) {
            const std::string problem = cameraProblem(cameraAtFrame(scene_, frame));
            if (problem.empty()) continue;
            // Blame the first keyframe at or after the frame (the last before it, past the end).
            auto blamed = std::find_if(keyframes_.begin(), keyframes_.end(),
                                       [&](const KeyframeBlock& k) { return k.frame >= frame; });
            if (blamed == keyframes_.end()) --blamed;
            throw Error(blamed->where, fmt::format("the camera of frame {} is not valid: {}", frame, problem));
        }
    }

    void light(BlockReader& r) {
        auto position = r.vec3("Position");
        auto direction = r.vec3("Direction");
        auto intensity = r.colour("Intensity");
        auto radius = r.number("Radius");
        auto samples = r.integer("Samples");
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
            if (radius) r.fail("Radius", "'Radius' makes a point light a disc; a directional light has no size");
            if (samples) r.fail("Samples", "'Samples' counts a disc light's shadow rays; a directional light has no size");
        }
        light.intensity = intensity.value_or(light.intensity);
        light.radius = radius.value_or(light.radius);
        light.samples = samples.value_or(light.samples);
        checkNonNegative(r, "Intensity", light.intensity);
        checkNonNegative(r, "Radius", light.radius);
        checkPositive(r, "Samples", light.samples);
        checkAtMost(r, "Samples", light.samples, maxSamples, "the samples limit");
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
        static constexpr std::string_view patterns[] = {"Checker"};
        auto pattern = r.word("Pattern", patterns);
        auto diffuse2 = r.colour("Diffuse2");
        auto patternScale = r.number("PatternScale");
        auto diffuseMap = r.string("DiffuseMap");
        auto mapScale = r.number("MapScale");
        auto transmission = r.colour("Transmission");
        auto ior = r.number("IOR");
        auto fresnel = r.boolean("Fresnel");
        auto absorption = r.colour("Absorption");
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
        readTexture(r, m, pattern, diffuse2, patternScale, diffuseMap, mapScale);
        m.transmission = transmission.value_or(m.transmission);
        m.ior = ior.value_or(m.ior);
        m.fresnel = fresnel.value_or(m.fresnel);
        m.absorption = absorption.value_or(m.absorption);
        checkNonNegative(r, "Transmission", m.transmission);
        checkPositive(r, "IOR", m.ior);
        checkNonNegative(r, "Absorption", m.absorption);
        scene_.materials.push_back(m);
    }

    // The Pattern and DiffuseMap keys of a Material block (scene/texture.h).
    void readTexture(const BlockReader& r, Material& m, const std::optional<std::string>& pattern,
                     const std::optional<Colour>& diffuse2, const std::optional<double>& patternScale,
                     const std::optional<std::string>& diffuseMap, const std::optional<double>& mapScale) {
        if (pattern) m.pattern = Material::Pattern::Checker;
        if (!pattern && (diffuse2 || patternScale))
            r.fail(diffuse2 ? "Diffuse2" : "PatternScale",
                   fmt::format("'{}' needs 'Pattern = Checker'", diffuse2 ? "Diffuse2" : "PatternScale"));
        m.diffuse2 = diffuse2.value_or(m.diffuse2);
        m.patternScale = patternScale.value_or(m.patternScale);
        checkNonNegative(r, "Diffuse2", m.diffuse2);
        checkPositive(r, "PatternScale", m.patternScale);
        if (!diffuseMap) {
            if (mapScale) r.fail("MapScale", "'MapScale' needs a 'DiffuseMap'");
            return;
        }
        m.mapScale = mapScale.value_or(m.mapScale);
        checkPositive(r, "MapScale", m.mapScale);
        std::filesystem::path path(*diffuseMap);
        if (path.is_relative()) path = std::filesystem::path(baseDir_) / path;
        const std::string name = path.lexically_normal().string();
        auto [known, inserted] = textureFiles_.emplace(name, static_cast<std::uint32_t>(scene_.textures.size()));
        if (inserted) {
            if (!std::filesystem::is_regular_file(path)) r.fail("DiffuseMap", fmt::format("image file '{}' not found", name));
            try {
                scene_.textures.push_back(loadTexture(name));
            } catch (const Error& e) {
                r.fail("DiffuseMap", e.message());
            }
            scene_.inputs.push_back(name);
        }
        m.diffuseMap = known->second;
    }

    // An object block: its kind's reader (scene/shape_block.h) gives the shape, which becomes
    // the scene's next object.
    template <class Shape, Shape (*read)(ShapeBlock&)>
    void object(BlockReader& r) {
        ShapeBlock block(r, scene_, baseDir_, file_, meshFiles_, memory_);
        Shape shape = read(block);
        if (scene_.objects.size() == maxObjects)
            r.failAtBlock(fmt::format("too many objects: the limit is {} objects in a scene", maxObjects));
        if (!memory_.reserve(estimatedObjectBytes(sizeof(Shape))))
            r.failAtBlock(memory_.refusal(fmt::format("the scene of {} objects", scene_.objects.size() + 1),
                                          memory_.estimate() + estimatedObjectBytes(sizeof(Shape))));
        std::vector<Shape>& shapes = scene_.of<Shape>();
        makeRoom(shapes);
        makeRoom(scene_.objects);
        Object object{ShapeRef{ShapeTraits<Shape>::kind, static_cast<std::uint32_t>(shapes.size())}, 0};
        // A material already read is the object's now (an id, once known, stays so); one that may
        // come later waits for resolveMaterials, which reports it if it never does.
        if (block.materialId) {
            if (auto known = materialIds_.find(*block.materialId); known != materialIds_.end())
                object.material = static_cast<std::uint32_t>(known->second.index);
            else
                materialUses_.push_back({scene_.objects.size(), *block.materialId, block.materialAt});
        }
        for (const ShapeBlock::PartMaterial& part : block.partMaterials)
            materialUses_.push_back({scene_.objects.size(), part.id, part.where, part.part});
        if (!isIdentity(block.worldFromObject)) {
            object.transform = static_cast<std::uint32_t>(scene_.transforms.size());
            scene_.transforms.emplace_back(block.worldFromObject);
        }
        scene_.objects.push_back(object);
        shapes.push_back(std::move(shape));
    }

    // An array about to grow gets room for every block the text may still hold (a scene file of
    // one kind of object then never grows its arrays by copying them), or double its size. The
    // room not used is address space, never touched, so it costs no memory.
    template <class T>
    void makeRoom(std::vector<T>& array, std::size_t more = 1) const {
        if (array.size() + more <= array.capacity()) return;
        const std::size_t blocksLeft = blocksInText_ > blocksRead_ ? blocksInText_ - blocksRead_ : 0;
        array.reserve(array.size() + std::max<std::size_t>({array.size(), blocksLeft + 1, more, 16}));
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
                throw Error(SourceLocation{file_, use.where.line, use.where.column},
                            fmt::format("unknown material id {} ({})", use.id, knownIds(use.id)));
            const auto material = static_cast<std::uint32_t>(found->second.index);
            Object& object = scene_.objects[use.object];
            if (use.part == MaterialUse::wholeObject) {
                object.material = material;
                continue;
            }
            forEachShapeType([&]<class Shape>(std::type_identity<Shape>) {
                if constexpr (requires(Shape& shape) { setPartMaterial(shape, use.part, material); })
                    if (ShapeTraits<Shape>::kind == object.shape.kind)
                        setPartMaterial(scene_.of<Shape>()[object.shape.index], use.part, material);
            });
        }
    }

    struct MaterialSlot {
        std::size_t    index;  // into Scene::materials
        SourceLocation where;  // of the Id value
    };

    std::string_view            text_;
    Parser                      parser_;
    const std::string&          file_;
    std::size_t                 blocksInText_;    // its '{': at least as many as it has blocks
    std::size_t                 blocksRead_ = 0;  // top-level blocks so far
    std::string                 baseDir_;   // resolves relative File paths
    MemoryBudget&               memory_;    // what the scene so far is estimated to need
    Scene                       scene_;
    std::optional<SourceLocation> firstImage_, firstCamera_, firstAnimation_;
    bool framesGiven_ = false;  // the Animation block sets Frames
    std::map<int, MaterialSlot> materialIds_;  // ordered, so messages list ids in order
    std::map<std::string, std::uint32_t> meshFiles_;  // mesh file -> index into Scene::meshData
    std::map<std::string, std::uint32_t> textureFiles_;  // image file -> index into Scene::textures
    std::vector<MaterialUse>    materialUses_;
    struct KeyframeBlock {
        int                   frame;
        SourceLocation        where;  // of its Frame
        std::optional<Vec3>   position, lookAt, up;
        std::optional<double> fovY;
    };
    std::vector<KeyframeBlock>  keyframes_;
};

}  // namespace

Scene buildScene(std::string_view text, const std::string& fileName, const std::string& baseDir, MemoryBudget& memory,
                 int threads, std::size_t minChunkBytes) {
    if (threads <= 0) threads = tbb::info::default_concurrency();
    return Builder(text, fileName, baseDir, memory).run(threads, minChunkBytes);
}

}  // namespace raycast
