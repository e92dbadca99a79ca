// The node registry: each model node type that is not a primitive (blends, CSG, transforms,
// warps, controlled blends) is described once, next to its class — its scene name, its keys
// and how it is built from them — as the skeleton types are (skeleton/skeleton_type.h). The
// scene parser reads any registered type's keys by their kinds; the scene format's node
// reference is generated from the same descriptions.
#pragma once

#include <functional>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "blobtex/skeleton/type_keys.h"

namespace blobtex {

class Node;

// A node's checked key values, plus its parsed children (Child and Children keys).
class NodeArgs : public TypeArgs {
  public:
    void SetChildren(const std::string& key, std::vector<std::unique_ptr<Node>> children);
    // Each once: the children move into the node being built.
    std::vector<std::unique_ptr<Node>> TakeChildren(std::string_view key);
    std::unique_ptr<Node> TakeChild(std::string_view key);

  private:
    std::map<std::string, std::vector<std::unique_ptr<Node>>, std::less<>> children_;
};

struct NodeType {
    std::string name;     // the scene key, e.g. "blend"
    std::string summary;  // the field it makes, for the reference
    std::vector<TypeKey> keys;
    // The body may be a bare list of nodes, read as the (Children) key `children`.
    bool listForm = false;
    // Builds the node from checked values; throws (TypeArgs::Fail) on values that are each
    // valid but not together (a taper whose `to` is not above its `from`).
    std::function<std::unique_ptr<Node>(NodeArgs&)> build;
};

void RegisterNodeType(const NodeType& type);
std::span<const NodeType* const> NodeTypes();
std::span<const NodeType* const> BuiltInNodeTypes();
const NodeType* FindNodeType(std::string_view name);

// The scene format's reference of node types (Markdown), checked against docs/scene-format.md.
std::string NodeReference(std::span<const NodeType* const> types = NodeTypes());

}  // namespace blobtex
