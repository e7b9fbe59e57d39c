#include "gpu/scene_buffers.h"

#include <bit>
#include <cmath>
#include <cstring>
#include <limits>

#include <fmt/format.h>

#include "gpu/gl_context.h"

namespace raycast::gpu {
namespace {

using Vec4 = std::array<float, 4>;

float f(double x) { return static_cast<float>(x); }
float bits(std::uint32_t x) { return std::bit_cast<float>(x); }
Vec4 vec4(const Vec3& v, float w) { return {f(v.x), f(v.y), f(v.z), w}; }

// The placement of an object without a transform.
const Transform untransformed{Affine{}};

std::uint32_t checked32(std::size_t n, const char* what) {
    if (n > std::numeric_limits<std::uint32_t>::max())
        throw GpuError(fmt::format("the scene exceeds the GPU renderer's limits: {} {} do not fit 32-bit offsets", n, what));
    return static_cast<std::uint32_t>(n);
}

// The most supports that hold one term's centre: how many terms a ray meets at once near there,
// which sizes the GPU's list of a ray's terms (trace_program.h).
int overlapAtCentres(const BlobBvh& blob) {
    int most = 0;
    for (const BlobTermGroup& g : blob.groups)
        for (std::size_t lane = 0; lane < WideBvh::groupSize; ++lane) {
            if (!(g.cutoff[lane] > -INFINITY)) continue;  // an unused lane
            const Vec3 p{g.cx[lane], g.cy[lane], g.cz[lane]};
            int count = 0;
            blob.bvh.forEachAt(p, [&](std::uint32_t group) {
                const BlobTermGroup& t = blob.groups[group];
                for (std::size_t k = 0; k < WideBvh::groupSize; ++k) {
                    const Vec3 d = p - Vec3{t.cx[k], t.cy[k], t.cz[k]};
                    count += t.kx[k] * d.x * d.x + t.ky[k] * d.y * d.y + t.kz[k] * d.z * d.z < t.cutoff[k];
                }
            });
            most = std::max(most, count);
        }
    return most;
}

// Levels of a binary BVH (nodes[0] the root): the scene traversal's stack holds one entry per level.
int depthOf(const std::vector<BvhNode>& nodes) {
    if (nodes.empty()) return 0;
    int deepest = 0;
    std::vector<std::pair<std::uint32_t, int>> open{{0u, 1}};
    while (!open.empty()) {
        const auto [n, depth] = open.back();
        open.pop_back();
        deepest = std::max(deepest, depth);
        if (nodes[n].count == 0) {
            open.push_back({nodes[n].offset, depth + 1});
            open.push_back({nodes[n].offset + 1, depth + 1});
        }
    }
    return deepest;
}

// Levels of an 8-wide BVH whose inner references are plain node indices and whose leaves or
// empty slots have `leafBit` set (TriangleBvh, WideBvh), from `root`.
template <class Child>
int wideDepthOf(std::uint32_t root, std::uint32_t leafBit, Child&& child) {
    if (root & leafBit) return 0;
    int deepest = 0;
    std::vector<std::pair<std::uint32_t, int>> open{{root, 1}};
    while (!open.empty()) {
        const auto [n, depth] = open.back();
        open.pop_back();
        deepest = std::max(deepest, depth);
        for (int slot = 0; slot < 8; ++slot) {
            const std::uint32_t c = child(n, slot);
            if (!(c & leafBit)) open.push_back({c, depth + 1});
        }
    }
    return deepest;
}

class Builder {
public:
    explicit Builder(const SceneAccel& accel) : accel_(accel), scene_(accel.scene()) {}

    SceneBuffers build() {
        refuseWhatTheShadersDoNotDraw();
        std::vector<std::uint32_t> firstTexel;  // of each of the scene's textures
        for (const raycast::Texture& t : scene_.textures) {
            firstTexel.push_back(checked32(out_.texels.size(), "image map texels"));
            for (std::size_t i = 0; i < t.rgb.size(); i += 3) out_.texels.push_back({t.rgb[i], t.rgb[i + 1], t.rgb[i + 2], 0});
        }
        checked32(out_.texels.size(), "image map texels");
        for (const Material& m : scene_.materials) {
            out_.materials.push_back(material(m));
            if (m.diffuseMap != Material::noMap) {
                const raycast::Texture& t = scene_.textures[m.diffuseMap];
                out_.materials.back().mapTexel = firstTexel[m.diffuseMap];
                out_.materials.back().mapWidth = static_cast<std::uint32_t>(t.width);
                out_.materials.back().mapHeight = static_cast<std::uint32_t>(t.height);
            }
            out_.transmissive |= m.transmission != Colour{};
        }
        out_.maxDepth = scene_.image.maxDepth;
        for (const Light& l : scene_.lights)
            out_.lights.push_back({{f(l.position.x), f(l.position.y), f(l.position.z)}, l.kind == Light::Kind::Point ? 0.0f : 1.0f,
                                   {f(l.direction.x), f(l.direction.y), f(l.direction.z)}, f(l.radius),
                                   {f(l.intensity.x), f(l.intensity.y), f(l.intensity.z)}, static_cast<float>(l.samples)});
        for (const Light& l : scene_.lights) out_.discLights |= l.isDisc();
        meshWords_.assign(scene_.meshData.size(), MeshWords{});
        for (std::uint32_t i = 0; i < scene_.objects.size(); ++i) {
            const Object& o = scene_.objects[i];
            out_.objects.push_back({static_cast<std::uint32_t>(o.shape.kind), checked32(out_.shapeData.size(), "shape records"),
                                    o.material});
            out_.kinds |= 1u << static_cast<int>(o.shape.kind);
            const Transform& placed = o.transform == Object::untransformed ? untransformed : scene_.transforms[o.transform];
            if (o.shape.kind == ShapeKind::Csg)
                addCsg(scene_.csgs[o.shape.index], placed);
            else
                addRecord(o.shape);
            if (!placed.identity) out_.objects[i].transform = addTransform(placed);
        }
        // The CSGs' operands, objects of their own past the scene's (src/gpu/shaders/csg.glsl).
        for (const Operand& operand : operands_) {
            out_.objects.push_back({static_cast<std::uint32_t>(operand.shape.kind) | (operand.flipped ? kindFlipped : 0u),
                                    checked32(out_.shapeData.size(), "shape records"), operand.material});
            out_.kinds |= 1u << static_cast<int>(operand.shape.kind);
            addRecord(operand.shape);
            if (!operand.placed.identity) out_.objects.back().transform = addTransform(operand.placed);
        }
        const Bvh& bvh = accel_.bvh();
        out_.sceneNodes = bvh.nodes();
        for (std::uint32_t prim : bvh.primitives()) out_.sceneRefs.push_back(accel_.boundedObjects()[prim]);
        out_.unboundedFirst = checked32(out_.sceneRefs.size(), "scene references");
        out_.unboundedCount = checked32(accel_.unboundedObjects().size(), "unbounded objects");
        for (std::uint32_t object : accel_.unboundedObjects()) out_.sceneRefs.push_back(object);
        out_.sceneDepth = depthOf(out_.sceneNodes);
        return std::move(out_);
    }

private:
    // Surface kinds without their shader (the registry's drawnOnGpu) are refused by name, so that
    // --device gpu never shows a picture that differs from the CPU's.
    void refuseWhatTheShadersDoNotDraw() const {
        const auto kind = [&](ShapeRef shape) {
            visitShape(scene_, shape, [&]<class Shape>(const Shape&) {
                if (!ShapeTraits<Shape>::drawnOnGpu)
                    throw GpuError(fmt::format("the GPU renderer does not draw {} surfaces yet; --device cpu renders this scene",
                                               ShapeTraits<Shape>::name));
            });
        };
        for (const Object& o : scene_.objects) kind(o.shape);
        for (const Csg& csg : scene_.csgs)
            for (ShapeRef operand : csg.shapes) kind(operand);
    }

    static GpuMaterial material(const Material& m) {
        GpuMaterial g{};
        const auto put = [](float* to, const Colour& c) {
            to[0] = f(c.x);
            to[1] = f(c.y);
            to[2] = f(c.z);
        };
        put(g.diffuse, m.diffuse);
        g.shininess = f(m.shininess);
        put(g.ambient, m.ambient);
        g.reflection = f(m.reflection);
        put(g.specular, m.specular);
        g.ior = f(m.ior);
        put(g.transmission, m.transmission);
        g.fresnel = m.fresnel ? 1.0f : 0.0f;
        put(g.absorption, m.absorption);
        g.checker = m.pattern == Material::Pattern::Checker ? 1.0f : 0.0f;
        put(g.diffuse2, m.diffuse2);
        g.patternScale = f(m.patternScale);
        g.mapTexel = Material::noMap;
        g.mapScale = f(m.mapScale);
        return g;
    }

    void push(const Vec4& v) { out_.shapeData.push_back(v); }

    // objectFromWorld's rows [linear row, offset] x 3, then [the stretch bound of worldFromObject]
    // (src/gpu/shaders/common.glsl, transformRay); returns where it starts.
    std::uint32_t addTransform(const Transform& t) {
        const std::uint32_t at = checked32(out_.shapeData.size(), "shape records");
        const Affine& m = t.objectFromWorld;
        for (int r = 0; r < 3; ++r) push({f(m.linear[r][0]), f(m.linear[r][1]), f(m.linear[r][2]), f(m.offset[r])});
        push({f(t.scale), 0, 0, 0});
        return at;
    }

    void addRecord(const ShapeRef s) {
        switch (s.kind) {
            case ShapeKind::Plane: {
                const Plane& p = scene_.planes[s.index];
                push(vec4(p.normal, f(p.distance)));
                break;
            }
            case ShapeKind::Sphere: {
                const Sphere& p = scene_.spheres[s.index];
                push(vec4(p.centre, f(p.radius)));
                break;
            }
            case ShapeKind::Cylinder: {
                const Cylinder& c = scene_.cylinders[s.index];
                push(vec4(c.start, f(c.radius)));
                push(vec4(c.end, c.capped ? 1.0f : 0.0f));
                break;
            }
            case ShapeKind::Triangle: {
                const Triangle& t = scene_.triangles[s.index];
                for (const Vec3& v : {t.v0, t.v1, t.v2}) push(vec4(v, 0));
                break;
            }
            case ShapeKind::Quadric: {
                const Quadric& q = scene_.quadrics[s.index];
                push({f(q.a), f(q.b), f(q.c), f(q.d)});
                push({f(q.e), f(q.f), f(q.g), f(q.h)});
                push({f(q.i), f(q.j), q.clipped ? 1.0f : 0.0f, 0});
                push(vec4(q.clipped ? q.box.lo : Vec3{}, 0));
                push(vec4(q.clipped ? q.box.hi : Vec3{}, 0));
                break;
            }
            case ShapeKind::Box: {
                const Box& b = scene_.boxes[s.index];
                push(vec4(b.lo, 0));
                push(vec4(b.hi, 0));
                break;
            }
            case ShapeKind::Torus: {
                const Torus& t = scene_.tori[s.index];
                push(vec4(t.centre, f(t.majorRadius)));
                push(vec4(t.axis, f(t.minorRadius)));
                break;
            }
            case ShapeKind::Cone: {  // the frame of src/geometry/cone.cpp, computed in double
                const Cone& c = scene_.cones[s.index];
                const Vec3 d = c.end - c.start;
                const double height = length(d);
                push(vec4(c.start, f(c.startRadius)));
                push(vec4(d / height, f(height)));
                push({f((c.endRadius - c.startRadius) / height), f(c.endRadius), c.capped ? 1.0f : 0.0f, 0});
                break;
            }
            case ShapeKind::Disc: {
                const Disc& d = scene_.discs[s.index];
                push(vec4(d.centre, f(d.radius)));
                push(vec4(d.normal, f(d.innerRadius)));
                break;
            }
            case ShapeKind::Csg: break;  // addCsg
            case ShapeKind::Mesh: addMesh(scene_.meshes[s.index]); break;
            case ShapeKind::Blob: addBlob(scene_.blobs[s.index], accel_.inner().blobs.structure(s.index)); break;
            case ShapeKind::Implicit: {
                const Implicit& m = scene_.implicits[s.index];
                push(vec4(m.box.lo, bits(checked32(out_.implicitShapes.size(), "implicit surfaces"))));
                push(vec4(m.box.hi, f(length(m.box.extent()))));
                out_.implicitShapes.push_back(s.index);
                break;
            }
        }
    }

    // Where a mesh's arrays start in the heap, in 16-byte words (indices, normals and texture
    // coordinates: in 4-byte scalars), laid out the first time an instance names the mesh.
    struct MeshWords {
        bool placed = false;
        std::uint32_t nodes = 0, packs = 0, indices = 0, normals = 0, texcoords = 0;
    };

    std::uint32_t appendHeap(const void* data, std::size_t bytes, const char* what) {
        if (const std::size_t gap = (heapAlignWords - out_.meshHeapWords % heapAlignWords) % heapAlignWords) {
            out_.meshHeap.push_back({nullptr, gap * 16});  // zeros up to the next multiple of heapAlignWords
            out_.meshHeapWords += gap;
        }
        const std::size_t word = out_.meshHeapWords;
        const std::size_t whole = bytes - bytes % 16;
        if (whole > 0) out_.meshHeap.push_back({data, whole});
        if (bytes % 16) {  // the last part word: its bytes, then zeros
            auto& tail = out_.heapTails.emplace_back();
            tail.fill(0);
            std::memcpy(tail.data(), static_cast<const std::uint8_t*>(data) + whole, bytes % 16);
            out_.meshHeap.push_back({tail.data(), 16});
        }
        out_.meshHeapWords += (bytes + 15) / 16;
        checked32(out_.meshHeapWords, what);
        return static_cast<std::uint32_t>(word);
    }

    void addMesh(const MeshInstance& instance) {
        const TriangleMesh& mesh = scene_.meshData[instance.mesh];
        MeshWords& w = meshWords_[instance.mesh];
        const TriangleBvh& bvh = accel_.inner().meshes.bvh(instance.mesh);
        const bool smooth = !mesh.geometry.normals.empty(), textured = !mesh.geometry.texcoords.empty();
        if (!w.placed) {
            w.placed = true;
            static_assert(sizeof(WideNode) == 256 && sizeof(TrianglePack) == 320);
            w.nodes = bvh.nodeCount() ? appendHeap(&bvh.node(0), bvh.nodeCount() * sizeof(WideNode), "mesh words") : 0;
            w.packs = bvh.packCount() ? appendHeap(&bvh.pack(0), bvh.packCount() * sizeof(TrianglePack), "mesh words") : 0;
            // The corners' indices, for the vertex normals and the texture coordinates they name.
            const auto& g = mesh.geometry;
            const auto scalars = [&](const auto& array) {
                return checked32(std::size_t{appendHeap(array.data(), array.size() * sizeof(array[0]), "mesh words")} * 4,
                                 "mesh scalars");
            };
            if (smooth || textured) w.indices = scalars(g.indices);
            if (smooth) w.normals = scalars(g.normals);
            if (textured) w.texcoords = scalars(g.texcoords);
            out_.meshDepth = std::max(out_.meshDepth, wideDepthOf(bvh.root(), TriangleBvh::leafBit, [&](std::uint32_t n, int slot) {
                                          return bvh.node(n).child[slot];
                                      }));
        }
        push({bits(w.nodes), bits(w.packs), bits(bvh.root()), bits(smooth ? 1u : 0u)});
        push({bits(w.indices), bits(w.normals), bits(w.texcoords), bits(textured ? 1u : 0u)});
    }

    void addBlob(const Blob& blob, const BlobBvh& structure) {
        const auto termBase = checked32(out_.blobTerms.size(), "blob terms");
        const auto nodeBase = checked32(out_.blobNodes.size(), "blob BVH nodes");
        for (std::size_t slot = 0; slot < structure.groups.size() * WideBvh::groupSize; ++slot) {
            const BlobTermGroup& g = structure.groups[slot / WideBvh::groupSize];
            const std::size_t lane = slot % WideBvh::groupSize;
            GpuBlobTerm t{};
            t.centre[0] = f(g.cx[lane]);
            t.centre[1] = f(g.cy[lane]);
            t.centre[2] = f(g.cz[lane]);
            t.cutoff = f(g.cutoff[lane]);
            t.falloff[0] = f(g.kx[lane]);
            t.falloff[1] = f(g.ky[lane]);
            t.falloff[2] = f(g.kz[lane]);
            t.core = f(g.core[lane]);
            t.strength = f(g.strength[lane]);
            t.inverseK = f(g.inverseK[lane]);
            const Colour c = blob.byElement ? structure.colour[slot] : Colour{-1, -1, -1};
            t.colour[0] = f(c.x);
            t.colour[1] = f(c.y);
            t.colour[2] = f(c.z);
            out_.blobTerms.push_back(t);
        }
        const auto nodes = structure.bvh.nodes();
        out_.blobNodes.insert(out_.blobNodes.end(), nodes.begin(), nodes.end());
        if (!nodes.empty())
            out_.blobDepth = std::max(out_.blobDepth, wideDepthOf(0, WideBvh::leafBit, [&](std::uint32_t n, int slot) {
                                          const bool empty = nodes[n].bounds[0][slot] > nodes[n].bounds[1][slot];
                                          return empty ? WideBvh::leafBit : nodes[n].child[slot];
                                      }));
        out_.blobOverlap = std::max(out_.blobOverlap, overlapAtCentres(structure));
        push({f(blob.threshold), blob.byElement ? 1.0f : 0.0f, blob.anyNegative ? 1.0f : 0.0f, blob.isotropic ? 1.0f : 0.0f});
        push({f(blob.scale), bits(termBase), bits(nodeBase), bits(checked32(nodes.size(), "blob BVH nodes"))});
        push({f(blob.kappa), 0, 0, 0});
    }

    // A CSG's record, nodes and leaves (src/gpu/shaders/csg.glsl); its operands become objects
    // after the scene's, each placed by the whole of its placement (the CSG object's after its own).
    void addCsg(const Csg& csg, const Transform& placed) {
        if (csg.nodes.size() > maxCsgNodes)
            throw GpuError(fmt::format("the scene exceeds the GPU renderer's limits: a CSG of {} operations and operands "
                                       "(it holds {})", csg.nodes.size(), maxCsgNodes));
        const std::size_t record = out_.shapeData.size();
        const auto nodeBase = checked32(record + 3, "shape records");
        const auto leafBase = checked32(record + 3 + 2 * csg.nodes.size(), "shape records");
        push({bits(nodeBase), bits(static_cast<std::uint32_t>(csg.nodes.size())), bits(leafBase),
              bits(static_cast<std::uint32_t>(csg.leaves.size()))});
        push(vec4(csg.nodes[0].box.lo, 0));
        push(vec4(csg.nodes[0].box.hi, 0));
        for (const CsgNode& n : csg.nodes) {
            std::uint32_t first = n.count ? csg.operands[n.first] : 0;
            if (n.op == CsgNode::Op::Operand) {
                const ShapeRef shape = csg.shapes[n.shape];
                first = checked32(scene_.objects.size() + operands_.size(), "objects");
                const Affine csgFromOperand = n.transform == CsgNode::none ? Affine{} : csg.transforms[n.transform].worldFromObject;
                operands_.push_back({shape, n.material, n.flipped, Transform(compose(placed.worldFromObject, csgFromOperand))});
            }
            push({bits(static_cast<std::uint32_t>(n.op)), bits(n.parent), bits(first), bits(n.count)});
            push({f(n.tolerance), 0, 0, 0});
        }
        for (std::size_t k = 0; k < csg.leaves.size(); k += 4) {
            Vec4 four{};
            for (std::size_t j = k; j < std::min(k + 4, csg.leaves.size()); ++j) four[j - k] = bits(csg.leaves[j]);
            push(four);
        }
        out_.csgLeaves = std::max(out_.csgLeaves, static_cast<int>(csg.leaves.size()));
    }

    // One bit per node in the shader's classification masks.
    static constexpr std::size_t maxCsgNodes = 32;
    static constexpr std::uint32_t kindFlipped = 0x80000000u;

    struct Operand {
        ShapeRef      shape;
        std::uint32_t material;
        bool          flipped;
        Transform     placed;  // world from the operand's coordinates
    };

    const SceneAccel& accel_;
    const Scene& scene_;
    SceneBuffers out_;
    std::vector<Operand> operands_;
    std::vector<MeshWords> meshWords_;
};

}  // namespace

SceneBuffers layOutScene(const SceneAccel& accel) { return Builder(accel).build(); }

}  // namespace raycast::gpu
