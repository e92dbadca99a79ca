// One point of a scene described as `blobtex probe` prints it: the field, its gradient, every
// primitive's eq.-3 weight and, under a mapping, each one's (u, v), method, steps and path end,
// and the eq.-3 colour. The live explorer answers a click with the same object.
#pragma once

#include <nlohmann/json.hpp>

#include "blobtex/attrib/texture_mapper.h"
#include "blobtex/blobtree/compiled_field.h"

namespace blobtex {

nlohmann::ordered_json DescribePoint(const CompiledField& field, const TextureMapper& mapper,
                                     const Vec3& p);

}  // namespace blobtex
