// Shared storage for nodes with several children (blends and CSG).
#pragma once

#include <memory>
#include <vector>

#include "blobtex/blobtree/node.h"

namespace blobtex {

class CompositeNode : public Node {
  public:
    CompositeNode(std::string kind, NodeRole role, std::vector<std::unique_ptr<Node>> children)
        : Node(std::move(kind), role), children_(std::move(children)) {}

    Box SupportBox() const override;               // the union of the children's (blends, union)
    bool VanishesOutsideSupport() const override;  // if every child does
    void ForEachChild(const std::function<void(const Node&)>& visit) const override {
        for (const auto& c : children_) visit(*c);
    }
    const std::vector<std::unique_ptr<Node>>& Children() const { return children_; }

  protected:
    std::vector<std::unique_ptr<Node>> children_;
};

}  // namespace blobtex
