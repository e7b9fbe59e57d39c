// The Union, Intersection and Difference blocks (docs/scene-format.md, "Constructive solid
// geometry"): two or more solid operands, object blocks or nested CSG blocks, read into one
// Csg tree (geometry/csg.h). Each operand is read by its kind's own reader, so it takes every
// key it takes as an object (its placement too, composed with the enclosing blocks'), and its
// surface goes into the scene's array of its kind without becoming an object.
#include <algorithm>
#include <optional>

#include <fmt/format.h>

#include "scene/block_checks.h"
#include "scene/shape_block.h"

namespace raycast {
namespace {

using Op = CsgNode::Op;

struct InheritedMaterial {
    int     id;
    TextPos where;  // in the scene file
};

class CsgReader {
public:
    CsgReader(Csg& csg, ShapeBlock& top) : csg_(csg), top_(top) {}

    // The operation of block `block` (its keys not yet asked for) as node `node`.
    void operation(ShapeBlock& block, std::string_view type, std::uint32_t node, const Affine& csgFromBlock,
                   std::optional<InheritedMaterial> inherited, bool flipped) {
        BlockReader& r = block.keys;
        std::vector<const ast::Block*> operands;
        for (std::string_view name : operandTypes()) {
            const auto some = r.children(name);
            operands.insert(operands.end(), some.begin(), some.end());
        }
        // One vector holds a block's children, so their addresses are their file order.
        std::sort(operands.begin(), operands.end());
        block.finish();
        if (operands.size() < 2) r.failAtBlock(fmt::format("'{}' needs two or more operands, found {}", type, operands.size()));
        // The root's own placement is the object's, applied by the acceleration layer.
        const Affine csgFromThis = node == 0 ? Affine{} : compose(csgFromBlock, block.worldFromObject);
        if (block.materialId) inherited = InheritedMaterial{*block.materialId, block.materialAt};

        const Op op = type == "Union" ? Op::Union : type == "Intersection" ? Op::Intersection : Op::Difference;
        csg_.nodes[node].op = op;
        csg_.nodes[node].first = static_cast<std::uint32_t>(csg_.operands.size());
        csg_.nodes[node].count = static_cast<std::uint32_t>(operands.size());
        const auto nodeCount = static_cast<std::uint32_t>(csg_.nodes.size());
        for (std::uint32_t i = 0; i < operands.size(); ++i) {
            csg_.operands.push_back(nodeCount + i);
            CsgNode child;
            child.parent = node;
            child.position = i;
            csg_.nodes.push_back(child);
        }
        for (std::uint32_t i = 0; i < operands.size(); ++i) {
            const ast::Block& operand = *operands[i];
            const std::uint32_t child = nodeCount + i;
            const bool childFlipped = flipped != (op == Op::Difference && i > 0);
            BlockReader keys(operand, top_.sceneFile);
            ShapeBlock sub(keys, top_.scene, top_.baseDir, top_.sceneFile, top_.loadedFiles, top_.memory);
            if (std::find(Csg::blockNames.begin(), Csg::blockNames.end(), operand.type) != Csg::blockNames.end())
                operation(sub, operand.type, child, csgFromThis, inherited, childFlipped);
            else
                surface(sub, operand, child, csgFromThis, inherited, childFlipped);
        }
        csg_.nodes[node].box = boxOf(node);
    }

private:
    // Every block type that may stand as an operand: the solids, and the others too, so that
    // they are reported as no solids rather than as unknown nested blocks.
    static const std::vector<std::string_view>& operandTypes() {
        static const std::vector<std::string_view> names = [] {
            std::vector<std::string_view> all;
            forEachShapeType([&]<class Shape>(std::type_identity<Shape>) {
                for (std::string_view name : blockNames<Shape>()) all.push_back(name);
            });
            return all;
        }();
        return names;
    }

    void surface(ShapeBlock& block, const ast::Block& operand, std::uint32_t node, const Affine& csgFromBlock,
                 const std::optional<InheritedMaterial>& inherited, bool flipped) {
        bool read = false;
#define RAYCAST_CSG_OPERAND(Kind, Type, array, gpu)                                   \
    if (!read && operand.type == #Kind) {                                        \
        add<Type>(read##Kind##Block(block), block, operand, node, csgFromBlock, inherited, flipped); \
        read = true;                                                             \
    }
        RAYCAST_SHAPES(RAYCAST_CSG_OPERAND)
#undef RAYCAST_CSG_OPERAND
    }

    template <class Shape>
    void add(Shape shape, ShapeBlock& block, const ast::Block& operand, std::uint32_t node, const Affine& csgFromBlock,
             const std::optional<InheritedMaterial>& inherited, bool flipped) {
        const SourceLocation where{top_.sceneFile, operand.pos.line, operand.pos.column};
        if constexpr (!isSolidKind<Shape>) {
            throw Error(where, fmt::format("a {} encloses nothing: the operands of a CSG block must be solids", operand.type));
        } else {
            if constexpr (requires { notSolid(shape); })
                if (const char* why = notSolid(shape))
                    throw Error(where, fmt::format("{}: the operands of a CSG block must be solids", why));
            CsgNode& n = csg_.nodes[node];
            const Affine csgFromShape = compose(csgFromBlock, block.worldFromObject);
            const Aabb local = bounds(shape);
            n.tolerance = csgTolerance * (local.finite() ? length(local.extent()) : 1.0);
            n.flipped = flipped;
            if (!isIdentity(csgFromShape)) {
                n.transform = static_cast<std::uint32_t>(csg_.transforms.size());
                csg_.transforms.emplace_back(csgFromShape);
            }
            n.box = n.transform == CsgNode::none ? local : csg_.transforms[n.transform].boundsToWorld(local);
            if (block.materialId)
                top_.partMaterials.push_back({node, *block.materialId, block.materialAt});
            else if (inherited)
                top_.partMaterials.push_back({node, inherited->id, inherited->where});
            std::vector<Shape>& shapes = top_.scene.template of<Shape>();
            n.shape = static_cast<std::uint32_t>(csg_.shapes.size());
            csg_.shapes.push_back(ShapeRef{ShapeTraits<Shape>::kind, static_cast<std::uint32_t>(shapes.size())});
            csg_.leaves.push_back(node);
            shapes.push_back(std::move(shape));
        }
    }

    // An intersection reaches no further than the overlap of its operands' boxes, a difference
    // no further than its first operand; a union reaches all of its operands'.
    Aabb boxOf(std::uint32_t node) const {
        const CsgNode& n = csg_.nodes[node];
        Aabb box = csg_.nodes[csg_.operands[n.first]].box;
        if (n.op == Op::Difference) return box;
        for (std::uint32_t i = 1; i < n.count; ++i) {
            const Aabb& b = csg_.nodes[csg_.operands[n.first + i]].box;
            if (n.op == Op::Union)
                box.grow(b);
            else
                box = intersection(box, b);
        }
        return box;
    }

    Csg&        csg_;
    ShapeBlock& top_;
};

}  // namespace

Csg readCsgBlock(ShapeBlock& block) {
    Csg csg;
    csg.nodes.emplace_back();
    CsgReader(csg, block).operation(block, block.keys.type(), 0, Affine{}, std::nullopt, false);
    return csg;
}

}  // namespace raycast
