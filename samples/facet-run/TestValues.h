#pragma once
// The values of //TEST_INPUT lines (ubuffer(...), cbuffer(...), uniform(...), textures, samplers, new T{...},
// {...}, [...], numbers) with the options Slang's harness gives each kind. Internal to TestDirectives.cpp.
#include <string_view>

#include "DirectiveReader.h"
#include "TestDirectives.h"

namespace facet::run {

/// True for a word that starts a value of its own kind: ubuffer, cbuffer, uniform, Texture2D, Sampler, ...
bool isValueKindWord(std::string_view word);

/// The options in parentheses after a kind word (already read, starting at `at`), e.g. `(data=[1 2], stride=4)`.
Result<InputValue> parseKindValue(DirectiveReader& in, std::string_view kindName, const DirectiveLocation& at);

/// One value of the object form: `[out] KIND(...)`, `new T{...}`, `new{...}`, `{...}`, `[...]` or a number.
Result<InputValue> parseValue(DirectiveReader& in, uint32_t depth);

}  // namespace facet::run
