// Eq. 3: surface attributes interpolated by field weight, as corrected in docs/maths.md:
// a = Σ w_i a_i / Σ w_i with w_i = c_i f_i(m), passed through CSG nodes from the active child.
#pragma once

#include <vector>

#include "blobtex/blobtree/attributes.h"
#include "blobtex/blobtree/node.h"

namespace blobtex {

// The primitives contributing at p with normalised weights (summing to 1), or empty where no
// primitive contributes (F ≤ 0).
std::vector<PrimitiveWeight> AttributeWeights(const Node& root, const Vec3& p);

// The weighted blend of the primitives' linear attributes (colour, specular, roughness,
// metallic, emission, reflection); the texture fields are left empty. Empty weights give defaults.
Attributes InterpolateAttributes(const std::vector<PrimitiveWeight>& weights);

}  // namespace blobtex
