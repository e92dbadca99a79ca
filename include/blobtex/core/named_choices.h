// The names of an enumeration's values as users type them (`--aov uv`, `aov="uv"`), listed once
// beside the enumeration so that the command line and the Python module accept the same words.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace blobtex {

template <class E>
using NamedChoices = std::vector<std::pair<std::string, E>>;

}  // namespace blobtex
