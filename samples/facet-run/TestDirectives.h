#pragma once
// The `//TEST_INPUT` comments of a compute test, as data. They follow the syntax of public Slang compute tests:
//
//   //TEST_INPUT:ubuffer(data=[0 1 2 3], stride=4):out,name=outputBuffer    a storage buffer, read back after
//   //TEST_INPUT:cbuffer(data=[1 2 3 4]):name=Params                        raw words of a uniform block
//   //TEST_INPUT:uniform(data=[7]):name=gParams.items[1].count              raw words at one field's offset
//   //TEST_INPUT: set outputBuffer = out ubuffer(data=[0 0 0 0], stride=4)  the object form of the same
//   //TEST_INPUT: set gBlock = new Params{ 3, 1.5, ubuffer(data=[1 2], stride=4) }   fields in declaration order
//   //TEST_INPUT: RWTexture2D(format=R32Uint, size=4, content=zero):name=tex   a storage image (2D: the RHI's)
//
// Parsing knows nothing about the shader: names and field orders are resolved later, against the program's
// reflected layout (InputBinder). Errors name the file, line and column of the offending text.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "facet/common/Result.h"

namespace facet::run {

/// Where a directive, or a value inside it, starts in the test file (1-based line and column).
struct DirectiveLocation {
    std::string file;
    uint32_t line = 0;
    uint32_t column = 0;
    /// "file:line:col", the prefix of every message about this place.
    std::string text() const;
};

/// One value given to a shader parameter.
struct InputValue {
    enum class Kind : uint8_t {
        StorageBuffer,  // ubuffer(...): a new storage buffer holding `words`
        UniformBlock,   // cbuffer(...): raw words for a constant buffer, a uniform block or a ParameterBlock's data
        UniformWords,   // uniform(...), or a literal number in the object form: raw words at a field's offset
        Object,         // new Type{ ... } or { ... }: `fields` fill the target's fields in declaration order
        StorageTexture, // RWTexture2D(format=R32Uint, size=4, content=zero): a new storage image
    };
    Kind kind = Kind::UniformWords;
    DirectiveLocation location;
    /// The initial contents: 32-bit words (integers as their two's complement, floats as IEEE bits).
    std::vector<uint32_t> words;
    /// ubuffer: bytes per element (the `stride=` option, 4 by default). 0 in other kinds.
    uint32_t stride = 0;
    /// ubuffer: marked `out`, so its words are printed after the dispatch.
    bool output = false;
    /// Object: the type written after `new` (empty for `{ ... }`), checked against the target's type.
    std::string typeName;
    std::vector<InputValue> fields;
    /// RWTexture2D: its width and height, format name (Slang's: R32Uint, R_Float32, RGBA32Float) and whether
    /// every component starts at one (`content=one`) instead of zero.
    uint32_t textureSize = 0;
    std::string textureFormat;
    bool contentOne = false;
};

/// One `//TEST_INPUT` line: a value for the shader parameter (or field path) `name`.
struct InputDirective {
    DirectiveLocation location;
    /// "outputBuffer", "gParams.items[1].count": the parameter, then fields and array elements.
    std::string name;
    InputValue value;
};

/// Everything a test file says about how to run it.
struct TestDirectives {
    std::vector<InputDirective> inputs;
    /// `//TEST_INPUT: globalSpecializationArg T` and `entryPointSpecializationArg T`, in order: the program's
    /// specialization arguments are the global ones, then the entry point's (Slang's order).
    std::vector<std::string> globalSpecializationArgs;
    std::vector<std::string> entryPointSpecializationArgs;
    /// Slang's older forms, `globalExistentialType T` / `entryPointExistentialType T`: the types of the
    /// interface-typed parameters alone (the specialization arguments then give the type_params and generic
    /// parameters), in order.
    std::vector<std::string> globalExistentialTypes;
    std::vector<std::string> entryPointExistentialTypes;
};

/// Parses every `//TEST_INPUT` comment of `source` (the text of file `path`). `//TEST(...)` and
/// `//TEST_DISABLED` lines are commands of Slang's own test runner and are ignored; any other `//TEST_INPUT`
/// form or option is an error naming it.
Result<TestDirectives> parseTestDirectives(std::string_view path, std::string_view source);

/// Parses the text after `//TEST_INPUT:` on one line; `location` is where that text starts.
Result<InputDirective> parseInputDirective(std::string_view text, const DirectiveLocation& location);

/// Parses one data word as the directives write it: an integer (decimal, or hexadecimal with 0x; negative ones
/// are stored as their two's complement) or a float written with a decimal point or exponent ("1.0", "-2.5e3").
Result<uint32_t> parseDataWord(std::string_view token);

}  // namespace facet::run
