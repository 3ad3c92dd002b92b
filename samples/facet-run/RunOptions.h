#pragma once
// facet-run's command line: which file, which backend, which entry point, and the compiler's search paths and
// macros. Parsing is separate from running so the unit tests can check it.
#include <string>
#include <utility>
#include <vector>

#include "TestCommand.h"
#include "facet/common/Result.h"
#include "facet/rhi/Types.h"

namespace facet::run {

struct RunOptions {
    std::string inputFile;
    rhi::Backend backend = rhi::Backend::Vulkan;
    std::string entryPoint = "computeMain";
    std::vector<std::string> searchPaths;                      // -I
    std::vector<std::pair<std::string, std::string>> defines;  // -D NAME[=VALUE]
    /// The Vulkan validation layer / GL debug output; any warning or error it reports fails the run.
    bool validation = true;
    bool printCode = false;  // --print-code: the emitted shader on stderr, for debugging a failure
    bool help = false;
    bool entryPointGiven = false;  // -entry on the command line (it wins over a //TEST line's)
    /// Options of Slang's harness given on the command line (-output-using-type, -Xslang X, -compute, ...).
    HarnessSettings harness;
    /// facetc's options (-matrix-layout-column-major, -warnings-disable 114, -specialize T, ...) and the input
    /// file, in order, as compiler::driver::parseOptions takes them.
    std::vector<std::string> compilerArguments;
    /// Ignore the file's //TEST lines (--ignore-test-lines): use only the command line.
    bool ignoreTestLines = false;
    /// --slang-text: print Slang's harness text ("%X" words, or typed with -output-using-type) instead of
    /// facet-run's eight-digit words (the default where the file's //TEST line is followed).
    bool slangText = false;
    /// --facet-words: facet-run's eight-digit words even where a //TEST line makes the default Slang's text.
    bool facetWords = false;
    /// --filecheck PREFIX: check the output against the file's PREFIX: lines (as filecheck-buffer=PREFIX).
    std::string fileCheckPrefix;
};

/// The --help text.
std::string usageText();

/// Parses the arguments after the program name. `-vk` is vulkan, `-gl` is gl-egl, `--backend NAME` names any
/// of vulkan, gl-egl, gl-osmesa. Options of Slang's harness go to `harness`; everything else must be an option
/// facetc takes (checked here, applied by compilerSettings).
Result<RunOptions> parseRunOptions(const std::vector<std::string>& arguments);

/// What the compiler options say, for the Session and the program request.
struct CompilerSettings {
    std::vector<std::string> searchPaths;
    std::vector<std::pair<std::string, std::string>> defines;
    bool columnMajor = false;  // -matrix-layout-column-major
    bool rowMajorGiven = false;
    bool warningsAsErrors = false;
    std::vector<int> warningsAsErrorsCodes;
    std::vector<int> disabledWarnings;
    std::vector<std::string> specializationArguments;  // -specialize
    std::vector<std::string> notes;  // options accepted with no effect on Facet's targets
};

/// Parses facetc-style `arguments` (which hold the input file) with facetc's own option table; options that
/// choose facetc's outputs (-target, -o, -entry, --emit, -reflection-json, ...) are errors here.
Result<CompilerSettings> compilerSettings(const std::vector<std::string>& arguments);

}  // namespace facet::run
