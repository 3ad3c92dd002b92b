#pragma once
// The options of Slang's test harness (render-test, as `//TEST:COMPARE_COMPUTE_EX(filecheck-buffer=CHECK):-vk
// -compute -shaderobj -output-using-type -Xslang -matrix-layout-column-major` writes them), on a //TEST line or
// on facet-run's command line: which become compiler arguments, which change how facet-run runs and prints,
// and which only select things of Slang's own harness (a graphics API, D3D's DXIL) and are ignored.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "TestDirectives.h"
#include "facet/common/Result.h"
#include "facet/rhi/Types.h"

namespace facet::run {

struct HarnessSettings {
    bool outputUsingType = false;  // -output-using-type: print values as their element type (Slang's text)
    std::string fileCheckPrefix;   // COMPARE_COMPUTE_EX(filecheck-buffer=PREFIX): check the output against PREFIX:
    std::vector<std::string> compilerArguments;  // -Xslang / -xslang / -compile-arg values, in order
    std::string entryPoint;                      // -entry NAME
    std::array<uint32_t, 3> dispatch = {1, 1, 1};  // -compute-dispatch X,Y,Z: thread groups
    bool hasDispatch = false;
};

/// Consumes the harness option at arguments[i] (and its value) into `into`. Returns false, consuming nothing,
/// when arguments[i] is no harness option; an option of Slang's harness that facet-run cannot honour (a
/// graphics or ray-tracing program) or a missing value is an error.
Result<bool> takeHarnessOption(const std::vector<std::string>& arguments, size_t& i, HarnessSettings& into);

/// The //TEST line facet-run follows for `backend`, among the file's compute commands (COMPARE_COMPUTE,
/// COMPARE_COMPUTE_EX): one that names Vulkan (for Vulkan) or GL (for GL) first, then one that names
/// Vulkan, then one that names no API, then the first. Null when the file has no compute command.
const TestCommandLine* chooseTestCommand(const std::vector<TestCommandLine>& commands, rhi::Backend backend);

/// The settings of one //TEST line: every option must be a harness option; errors name the option and line.
Result<HarnessSettings> harnessSettingsOf(const TestCommandLine& command);

}  // namespace facet::run
