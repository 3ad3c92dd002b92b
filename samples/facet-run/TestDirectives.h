#pragma once
// The `//TEST_INPUT` comments of a compute test, as data. They follow the syntax of Slang's own test harness
// (tools/render-test/shader-input-layout.cpp); samples/facet-run/README.md lists every accepted form:
//
//   //TEST_INPUT:ubuffer(data=[0 1 2 3], stride=4):out,name=outputBuffer    a storage buffer, read back after
//   //TEST_INPUT:cbuffer(data=[1 2 3 4]):name=Params                        raw words of a uniform block
//   //TEST_INPUT:uniform(data=[7]):name=gParams.items[1].count              raw words at one field's offset
//   //TEST_INPUT: set outputBuffer = out ubuffer(data=[0 0 0 0], stride=4)  the object form of the same
//   //TEST_INPUT: set gBlock = new Params{ 3, 1.5, ubuffer(data=[1 2], stride=4) }   fields in declaration order
//   //TEST_INPUT: set gCb = new{ values: [ 1, 2 ], scale: 2.0 };            named fields, arrays, a trailing ';'
//   //TEST_INPUT: Texture2D(size=4, content=chessboard):name=tex            textures (content as Slang makes it)
//   //TEST_INPUT: Sampler:name=samp                                         a sampler (Slang's: linear, wrap)
//   //TEST_INPUT: globalSpecializationArg MyType                            specialization arguments
//   //TEST_INPUT: type_conformance Impl:IFoo = 3                            a conformance with its id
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

/// What Slang's harness fills a texture with (generateTextureDataRGB8): every texel 0 or all bits set, a
/// chessboard of halves, or a gradient of x, y, z over the size.
enum class TextureContent : uint8_t { Zero, One, ChessBoard, Gradient };

/// A texture value: Texture1D/2D/3D/Cube and their RW forms, with the options of Slang's harness.
struct TextureInput {
    uint32_t dimension = 2;  // 1, 2 or 3
    bool cube = false;
    bool writable = false;  // RWTexture*: a storage image
    uint32_t size = 4;      // Slang's default
    uint32_t arrayLength = 0;  // 0: not an array texture
    uint32_t mipMaps = 0;      // 0: the whole chain (Slang's default), else that many levels
    TextureContent content = TextureContent::One;  // Slang's default
    std::string format;        // Slang's format name as written ("R32_FLOAT"); empty: R8G8B8A8_UNORM
    bool depth = false;        // `depth`: a depth texture
    std::string kindName;      // "Texture2D", for messages
    bool combined = false;     // TextureSampler2D: a texture and a (linear) sampler for a Sampler2D
};

/// One value given to a shader parameter.
struct InputValue {
    enum class Kind : uint8_t {
        StorageBuffer,  // ubuffer(...): a new storage buffer holding `words`
        UniformBlock,   // cbuffer(...): raw words for a constant buffer, a uniform block or a ParameterBlock's data
        UniformWords,   // uniform(...), or a literal number in the object form: raw words at a field's offset
        Object,         // new Type{ ... }, new{ ... } or { ... }: `fields` fill the target's fields
        Array,          // [ v0, v1, ... ]: array elements in order (fewer than the array holds leave the rest zero)
        Texture,        // Texture2D(...), RWTexture2D(...), ...: a new texture or storage image
        Sampler,        // Sampler(...): a new sampler
    };
    Kind kind = Kind::UniformWords;
    DirectiveLocation location;
    /// Inside `{ ... }`: the field this value fills when written `name: value` (else the next one in order).
    std::string fieldName;
    /// The initial contents: 32-bit words (integers as their two's complement, floats as IEEE bits).
    std::vector<uint32_t> words;
    /// A number of the object form as written ("0x4500", "2.5"): a field narrower or wider than 32 bits (half,
    /// int16_t, double, int64_t) takes it at its own width.
    std::string literal;
    /// ubuffer: bytes per element (the `stride=` option, 4 by default). 0 in other kinds.
    uint32_t stride = 0;
    /// ubuffer: marked `out`, so its contents are printed after the dispatch.
    bool output = false;
    /// Object: the type written after `new` (empty for `{ ... }` and `new{ ... }`), checked against the target.
    std::string typeName;
    std::vector<InputValue> fields;  // Object: fields; Array: elements
    TextureInput texture;            // Texture
    bool depthCompare = false;       // Sampler: `depthCompare`, a comparison sampler
    bool pointFiltering = false;     // Sampler: `filteringMode=point` (linear is Slang's default)
};

/// One `//TEST_INPUT` line that gives a value: a value for the shader parameter (or field path) `name`.
struct InputDirective {
    DirectiveLocation location;
    /// "outputBuffer", "gParams.items[1].count": the parameter, then fields and array elements.
    std::string name;
    InputValue value;
};

/// `//TEST_INPUT: globalSpecializationArg T` (and Slang's older spellings) or `entryPointSpecializationArg T`.
struct SpecializationDirective {
    DirectiveLocation location;
    std::string typeExpression;
};

/// `//TEST_INPUT: type_conformance Derived:Base [= id]`.
struct ConformanceDirective {
    DirectiveLocation location;
    std::string derivedType;
    std::string baseType;
    int64_t id = -1;  // -1: no id written
};

/// A `//TEST(...)` line: Slang's test-runner command, whose options tell how to compile and run the file.
struct TestCommandLine {
    DirectiveLocation location;
    std::string categories;  // "compute, vulkan" from //TEST(compute, vulkan)
    std::string command;     // COMPARE_COMPUTE, COMPARE_COMPUTE_EX, SIMPLE, ...
    std::string commandArguments;  // "filecheck-buffer=CHECK" from COMPARE_COMPUTE_EX(filecheck-buffer=CHECK)
    std::vector<std::string> options;  // the words after the second ':'
};

/// Everything a test file says about how to run it.
struct TestDirectives {
    std::vector<InputDirective> inputs;
    std::vector<SpecializationDirective> globalSpecializationArgs;
    std::vector<SpecializationDirective> entryPointSpecializationArgs;
    std::vector<ConformanceDirective> conformances;
    std::vector<TestCommandLine> commands;  // //TEST lines; //TEST_DISABLED lines are not run and not kept
    /// While parsing: the `begin_object` / `begin_array` values not yet closed by `end`, outermost first. The
    /// lines between fill them (an object's children by their `name=`, an array's in order).
    std::vector<InputDirective> openParents;
};

/// Parses every `//TEST_INPUT` and `//TEST` comment of `source` (the text of file `path`). A `//TEST_INPUT`
/// form or option facet-run does not know is an error naming it.
Result<TestDirectives> parseTestDirectives(std::string_view path, std::string_view source);

/// Parses the text after `//TEST_INPUT:` on one line into `into`; `location` is where that text starts.
Status parseInputLine(std::string_view text, const DirectiveLocation& location, TestDirectives& into);

/// Parses the text after `//TEST_INPUT:` of a line that gives a value (tests use it directly).
Result<InputDirective> parseInputDirective(std::string_view text, const DirectiveLocation& location);

/// Parses one data word as the directives write it: an integer (decimal, or hexadecimal with 0x; negative ones
/// are stored as their two's complement) or a float written with a decimal point or exponent ("1.0", "-2.5e3").
Result<uint32_t> parseDataWord(std::string_view token);

}  // namespace facet::run
