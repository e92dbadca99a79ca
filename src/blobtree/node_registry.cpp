// The registered node types. A new built-in type adds one line to BuiltInTypes().
#include "blobtex/blobtree/controlled_blend.h"
#include "blobtex/blobtree/csg.h"
#include "blobtex/blobtree/node_type.h"
#include "blobtex/blobtree/ricci_blend.h"
#include "blobtex/blobtree/sum_blend.h"
#include "blobtex/blobtree/transform.h"
#include "blobtex/blobtree/warp.h"
#include "blobtex/skeleton/type_registry.h"

namespace blobtex {

namespace {

std::vector<const NodeType*> BuiltInTypes() {
    return {&SumBlend::Description(),
            &RicciBlend::Description(),
            &CsgNode::Description(CsgOp::Union),
            &CsgNode::Description(CsgOp::Intersection),
            &CsgNode::Description(CsgOp::Difference),
            &ControlledBlend::Description(),
            &TransformNode::Description(),
            &TwistWarp::Description(),
            &TaperWarp::Description(),
            &BendWarp::Description()};
}

TypeRegistry<NodeType>& TheRegistry() {
    static TypeRegistry<NodeType> registry(BuiltInTypes());
    return registry;
}

}  // namespace

void NodeArgs::SetChildren(const std::string& key, std::vector<std::unique_ptr<Node>> children) {
    children_[key] = std::move(children);
}

std::vector<std::unique_ptr<Node>> NodeArgs::TakeChildren(std::string_view key) {
    const auto it = children_.find(key);
    BLOBTEX_CHECK(it != children_.end());  // not a Children key, or taken twice
    std::vector<std::unique_ptr<Node>> out = std::move(it->second);
    children_.erase(it);
    return out;
}

std::unique_ptr<Node> NodeArgs::TakeChild(std::string_view key) {
    std::vector<std::unique_ptr<Node>> one = TakeChildren(key);
    BLOBTEX_CHECK(one.size() == 1);
    return std::move(one[0]);
}

void RegisterNodeType(const NodeType& type) { TheRegistry().Add(type); }

std::span<const NodeType* const> NodeTypes() { return TheRegistry().All(); }

std::span<const NodeType* const> BuiltInNodeTypes() { return TheRegistry().BuiltIn(); }

const NodeType* FindNodeType(std::string_view name) { return TheRegistry().Find(name); }

std::string NodeReference(std::span<const NodeType* const> types) {
    std::string md;
    for (const NodeType* t : types) {
        md += KeyReference(t->name, t->summary, t->keys);
        if (t->listForm) md += "Or the list itself: `" + t->name + ": [A, B, …]`.\n\n";
    }
    return md;
}

}  // namespace blobtex
