#pragma once
// GLSL 450 to SPIR-V through the glslang library, in process, and SPIR-V validation through SPIRV-Tools
// (the same checks as the spirv-val tool). Thread-compatible: call from one thread at a time.
#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "facet/common/Result.h"
#include "facet/common/ShaderStage.h"

namespace facet::glsl {

/// The project's one stage enumeration (facet/common/ShaderStage.h).
using Stage = ShaderStage;

struct CompileOptions {
    bool optimize = false;             // glslang's size optimizer (runs on GLSL input only with size mode)
    std::string debugName = "shader";  // used in error messages
    int spirvMinorVersion = 0;         // SPIR-V 1.N (0-6); 4 and above need a Vulkan 1.2+ client
    bool debugInfo = false;            // OpSource (with the GLSL text), OpString and OpLine from its #line lines
};

/// Compiles Vulkan-flavoured GLSL 450 (set/binding layouts) to SPIR-V (1.0 unless options say otherwise).
/// Errors carry glslang's log, one "name:line: message" per problem.
Result<std::vector<uint32_t>> compileGlslToSpirv(Stage stage, std::string_view source,
                                                 const CompileOptions& options = {});

/// Compiles and links OpenGL-flavoured GLSL (`#version 450 core`, `binding = N`, combined samplers) the way
/// glslang does for an OpenGL 4.5 client, without producing code: what a GL driver's compiler would refuse.
Status checkOpenGlGlsl(Stage stage, std::string_view source, const CompileOptions& options = {});

/// Compiles the stages of one OpenGL program and links them together, as glLinkProgram would: the stage
/// interfaces and the uniform blocks every stage declares must match. `name` is used in error messages.
Status checkOpenGlProgram(const std::vector<std::pair<Stage, std::string>>& stages,
                          const std::string& name = "program");

/// SPIR-V words as assembly text (the format of spirv-dis), for `facetc -target spirv-asm` and for reading.
Result<std::string> disassembleSpirv(const std::vector<uint32_t>& words);

/// Runs SPIRV-Tools' optimizer: level 1 and 2 its performance passes, 3 those and then its size passes; 0 returns
/// the words unchanged. The result is validated by the optimizer itself.
Result<std::vector<uint32_t>> optimizeSpirv(const std::vector<uint32_t>& words, int level);

/// Runs the SPIR-V validator for the Vulkan 1.3 environment; the error holds the validator's message.
Status validateSpirv(const std::vector<uint32_t>& words);

}  // namespace facet::glsl
