#pragma once
// Field paths as the directives write them ("gScene.lights[1].position"): parsed into segments, so the binder
// can walk a reflected layout one field or array element at a time.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "facet/common/Result.h"

namespace facet::run {

/// One step of a path: a field name, or an array index.
struct PathSegment {
    std::string field;  // empty for an index
    uint32_t index = 0;
    bool isIndex() const { return field.empty(); }
};

/// Splits "a.b[1].c" into a, b, [1], c. The first segment is always a name.
Result<std::vector<PathSegment>> parseFieldPath(std::string_view path);

/// The segments written back as text ("b[1].c"), for messages.
std::string pathText(const std::vector<PathSegment>& segments, size_t first = 0);

}  // namespace facet::run
