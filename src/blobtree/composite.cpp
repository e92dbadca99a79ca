#include "blobtex/blobtree/composite.h"

namespace blobtex {

Box CompositeNode::SupportBox() const {
    Box b;
    for (const auto& c : children_) b.Extend(c->SupportBox());
    return b;
}

}  // namespace blobtex
