// A parsed scene with its compiled field and queries, as the Python module holds it: the
// C++ side of `blobtex.Scene` (python/blobtex/scene.py keeps the document it was read from).
#pragma once

#include <memory>
#include <string>

#include "blobtex/io/scene.h"
#include "blobtex/query/point_queries.h"

namespace blobtex::python {

struct CompiledScene {
    // Parses `text` as `blobtex render` would a file named `source` in `baseDir`; throws
    // blobtex::Error (FILE:LINE:COL) on bad input.
    CompiledScene(const std::string& text, const std::string& source, const std::string& baseDir)
        : scene(ParseScene(text, source, baseDir)),
          queries(std::make_unique<PointQueries>(scene)) {}

    Scene scene;
    std::unique_ptr<PointQueries> queries;  // refers to `scene`, which therefore never moves
};

}  // namespace blobtex::python
