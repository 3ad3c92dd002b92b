#pragma once
// facet-run's command line: which file, which backend, which entry point, and the compiler's search paths and
// macros. Parsing is separate from running so the unit tests can check it.
#include <string>
#include <utility>
#include <vector>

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
};

/// The --help text.
std::string usageText();

/// Parses the arguments after the program name. `-vk` is vulkan, `-gl` is gl-egl, `--backend NAME` names any
/// of vulkan, gl-egl, gl-osmesa.
Result<RunOptions> parseRunOptions(const std::vector<std::string>& arguments);

}  // namespace facet::run
