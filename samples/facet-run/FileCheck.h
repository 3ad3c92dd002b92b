#pragma once
// A FileCheck-style comparison, as Slang's tests use it through `filecheck-buffer=PREFIX`: the `PREFIX:` lines
// of the test file are matched, in order, against the text facet-run printed. Directives (LLVM FileCheck's):
//   PREFIX:        the pattern occurs at or after the end of the previous match (any later line)
//   PREFIX-NEXT:   ... on the line right after the previous match's line
//   PREFIX-SAME:   ... on the previous match's line, after it
//   PREFIX-NOT:    the pattern does not occur between the previous match and the next one
//   PREFIX-DAG:    consecutive DAG patterns occur after the previous match, in any order
//   PREFIX-EMPTY:  the line right after the previous match's line is empty
//   PREFIX-LABEL:  as PREFIX:
// Patterns are literal text with `{{regex}}` parts; runs of spaces and tabs match any run of them, and the
// pattern's leading and trailing spaces are ignored. `[[...]]` variables are an error (not supported).
#include <string_view>

#include "facet/common/Result.h"

namespace facet::run {

/// Checks `output` against the `prefix` directives of `source` (the test file `path`). The error names the
/// failing directive's line and what was searched.
Status fileCheck(std::string_view output, std::string_view path, std::string_view source, std::string_view prefix);

}  // namespace facet::run
