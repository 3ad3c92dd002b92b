#pragma once
// facetc's command line, in slangc's style, so build scripts written for slangc run unchanged where the feature
// exists (docs/facetc.md lists every option):
//   facetc [options] [--] FILE.slang...
//     -target spirv|spirv-asm|glsl|glsl-vk|glsl-gl   -entry NAME   -stage vertex|fragment|pixel|compute
//     -o FILE (pairs with the -entry to its left)   -specialize ARGS (repeated: appended)
//     -I DIR | -IDIR   -D NAME[=VALUE] | -DNAME[=VALUE]   -profile P   -O0..-O3   -g   -depfile FILE
//     -matrix-layout-row-major | -matrix-layout-column-major   -warnings-as-errors all|IDS
//     -warnings-disable IDS   -line-directive-mode none|default|standard|glsl   -no-codegen
//     -reflection-json FILE   -E   -dump-ir   --emit=tokens|preprocessed|ast|ir
// Every option may also be written with two dashes and with "=VALUE" ("--target=glsl-gl").
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "facet/common/Result.h"

namespace facet::compiler::driver {

/// What facetc writes: SPIR-V (binary or as assembly text) or GLSL of one of the two flavours.
enum class Target { Spirv, SpirvAsm, GlslVulkan, GlslGl };
enum class EmitKind { None, Tokens, Preprocessed, Ast, Ir };
enum class MatrixLayoutOption { Default, RowMajor, ColumnMajor };

struct EntryPointRequest {
    std::string name;
    std::string stage;       // "vertex", "fragment", "compute"; empty: from the function's [shader] attribute
    std::string outputFile;  // the -o to the entry's right (slangc's pairing); empty: Options::outputFile
};

struct Options {
    std::vector<std::string> inputFiles;
    std::vector<std::string> includePaths;
    std::vector<std::pair<std::string, std::string>> defines;  // -DNAME defines NAME as empty, as slangc does
    std::optional<Target> target;
    /// The -entry options in order. Empty: every function with a [shader("...")] attribute is compiled.
    std::vector<EntryPointRequest> entryPoints;
    std::string outputFile;  // an -o that pairs with no -entry: the program's single output
    /// The generic arguments, split at top-level commas and appended over repeated -specialize:
    /// "A,B<C,D>" -> {"A", "B<C,D>"}.
    std::vector<std::string> specializationArguments;
    std::string reflectionJsonFile;
    std::string depfile;
    EmitKind emit = EmitKind::None;
    MatrixLayoutOption matrixLayout = MatrixLayoutOption::Default;
    int optimizationLevel = 0;  // -O0..-O3: the SPIRV-Tools optimizer on SPIR-V (0: none)
    bool debugInfo = false;     // -g: OpLine/OpSource in SPIR-V, #line in GLSL
    bool lineDirectives = true; // -line-directive-mode none turns the #line of -g off
    int spirvMinorVersion = 0;  // -profile spirv_1_N (SPIR-V 1.N); 0 is glslang's default for Vulkan 1.0
    bool validateSpirv = true;  // -skip-spirv-validation turns spirv-val off
    bool noCodegen = false;     // -no-codegen: check and lay out, write no code
    bool warningsAsErrors = false;           // -warnings-as-errors all
    std::set<int> warningsAsErrorsCodes;     // -warnings-as-errors 114,319
    std::set<int> disabledWarnings;          // -warnings-disable 114 / -Wno-114
    /// Notes on accepted options that do not apply to Facet's targets (a D3D -profile): printed as warnings.
    std::vector<std::string> warnings;
    bool help = false;
    bool version = false;
};

/// Parses argv (without argv[0]). Unknown options (the message lists the valid ones), missing or bad values and
/// conflicting options are errors with a one-line message.
Result<Options> parseOptions(const std::vector<std::string>& arguments);
/// Splits "A,B<C,D>,E" at commas outside <> and () (the -specialize syntax).
std::vector<std::string> splitTopLevelCommas(const std::string& text);
std::string usageText();

}  // namespace facet::compiler::driver
