#include "blobtex/blobtree/composite.h"

namespace blobtex {

Box CompositeNode::SupportBox() const {
    Box b;
    for (const auto& c : children_) b.Extend(c->SupportBox());
    return b;
}

bool CompositeNode::VanishesOutsideSupport() const {
    for (const auto& c : children_)
        if (!c->VanishesOutsideSupport()) return false;
    return true;
}

}  // namespace blobtex
