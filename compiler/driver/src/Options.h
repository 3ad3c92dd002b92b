#pragma once
// facetc's command line, in the style slangc users know:
//   facetc FILE.slang [-I DIR] [-D NAME[=VALUE]] [-target spirv|spirv-asm|glsl-vk|glsl-gl]
//          [-entry NAME -stage vertex|fragment|compute]... [-o OUT] [-specialize ARGS]
//          [-reflection-json FILE] [--emit=tokens|preprocessed|ast|ir]
// Every option may also be written with two dashes and with "=VALUE" ("--target=glsl-gl").
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "facet/common/Result.h"

namespace facet::compiler::driver {

enum class Target { Spirv, SpirvAsm, GlslVulkan, GlslGl };
enum class EmitKind { None, Tokens, Preprocessed, Ast, Ir };

struct EntryPointRequest {
    std::string name;
    std::string stage;  // "vertex", "fragment", "compute"; empty when not given (inferred from attributes later)
};

struct Options {
    std::string inputFile;
    std::vector<std::string> includePaths;
    std::vector<std::pair<std::string, std::string>> defines;
    std::optional<Target> target;
    std::vector<EntryPointRequest> entryPoints;
    std::string outputFile;
    /// The entry point's generic arguments, split at top-level commas: "A,B<C,D>" -> {"A", "B<C,D>"}.
    std::vector<std::string> specializationArguments;
    std::string reflectionJsonFile;
    EmitKind emit = EmitKind::None;
    bool help = false;
    bool version = false;
};

/// Parses argv (without argv[0]). Unknown options, missing values and bad names are errors with a message.
Result<Options> parseOptions(const std::vector<std::string>& arguments);
/// Splits "A,B<C,D>,E" at commas outside <> and () (the -specialize syntax).
std::vector<std::string> splitTopLevelCommas(const std::string& text);
std::string usageText();

}  // namespace facet::compiler::driver
