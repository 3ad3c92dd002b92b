#include "TestCommand.h"

#include <algorithm>
#include <charconv>
#include <string_view>

namespace facet::run {

namespace {

// Slang's render-test picks a device or a source language with these; facet-run's backend is its own choice
// (--backend), so on a //TEST line they only help choose the line.
constexpr std::string_view kApiOptions[] = {"-vk", "-vulkan", "-gl", "-dx11", "-d3d11", "-dx12", "-d3d12", "-cpu",
                                            "-cuda", "-mtl", "-metal", "-wgpu", "-slang", "-hlsl", "-glsl", "-cpp",
                                            "-cxx", "-c", "-llvm"};
// Options of render-test that change nothing facet-run does: D3D's DXIL, how Slang's harness makes SPIR-V,
// its shader-object path (always on), device features it requires.
constexpr std::string_view kIgnoredFlags[] = {"-compute", "-shaderobj", "-use-dxil", "-emit-spirv-directly",
                                              "-emit-spirv-via-glsl", "-no-default-entry-point", "-only-startup",
                                              "-performance-profile", "-enable-debug-layers"};
constexpr std::string_view kIgnoredWithValue[] = {"-profile", "-render-features", "-render-feature", "-nvapi-slot"};
// Program kinds that are not one compute dispatch.
constexpr std::string_view kOtherPrograms[] = {"-graphics", "-gcompute", "-rt", "-mesh", "-task"};

template <size_t N>
bool among(const std::string_view (&list)[N], std::string_view word) {
    return std::find(std::begin(list), std::end(list), word) != std::end(list);
}

bool isApiOption(const std::string& option) { return among(kApiOptions, option); }

Result<std::array<uint32_t, 3>> parseDispatch(const std::string& text) {
    std::array<uint32_t, 3> size{};
    size_t begin = 0;
    for (int axis = 0; axis < 3; ++axis) {
        size_t end = axis < 2 ? text.find(',', begin) : text.size();
        if (end == std::string::npos) break;
        uint32_t value = 0;
        auto [stop, error] = std::from_chars(text.data() + begin, text.data() + end, value);
        if (error != std::errc() || stop != text.data() + end || value == 0) break;
        size[axis] = value;
        if (axis == 2) return size;
        begin = end + 1;
    }
    return makeError("-compute-dispatch needs X,Y,Z (three positive numbers), found '" + text + "'");
}

}  // namespace

Result<bool> takeHarnessOption(const std::vector<std::string>& arguments, size_t& i, HarnessSettings& into) {
    const std::string& option = arguments[i];
    auto value = [&]() -> Result<std::string> {
        if (i + 1 >= arguments.size()) return makeError("option " + option + " needs a value");
        return arguments[++i];
    };
    if (among(kIgnoredFlags, option) || isApiOption(option)) return true;
    if (among(kIgnoredWithValue, option)) {
        Result<std::string> ignored = value();
        if (!ignored.ok()) return ignored.error();
        return true;
    }
    if (among(kOtherPrograms, option))
        return makeError("option " + option + ": facet-run runs compute programs only (one compute dispatch)");
    if (option == "-allow-glsl" || option == "-source-language")
        return makeError("option " + option + ": facet-run compiles Slang source only");
    if (option == "-output-using-type") {
        into.outputUsingType = true;
        return true;
    }
    if (option == "-xslang" || option == "-Xslang" || option == "-compile-arg") {
        Result<std::string> argument = value();
        if (!argument.ok()) return argument.error();
        into.compilerArguments.push_back(argument.value());
        return true;
    }
    if (option == "-Xslang...") {  // every argument up to -X. goes to the compiler
        size_t end = i + 1;
        while (end < arguments.size() && arguments[end] != "-X.") ++end;
        if (end >= arguments.size()) return makeError("-Xslang... has no closing -X.");
        into.compilerArguments.insert(into.compilerArguments.end(), arguments.begin() + long(i) + 1,
                                      arguments.begin() + long(end));
        i = end;
        return true;
    }
    if (option == "-entry") {
        Result<std::string> name = value();
        if (!name.ok()) return name.error();
        into.entryPoint = name.value();
        return true;
    }
    if (option == "-compute-dispatch") {
        Result<std::string> text = value();
        if (!text.ok()) return text.error();
        Result<std::array<uint32_t, 3>> size = parseDispatch(text.value());
        if (!size.ok()) return size.error();
        into.dispatch = size.value();
        into.hasDispatch = true;
        return true;
    }
    return false;
}

const TestCommandLine* chooseTestCommand(const std::vector<TestCommandLine>& commands, rhi::Backend backend) {
    std::vector<const TestCommandLine*> compute;
    for (const TestCommandLine& command : commands)
        if (command.command == "COMPARE_COMPUTE" || command.command == "COMPARE_COMPUTE_EX") compute.push_back(&command);
    if (compute.empty()) return nullptr;
    auto names = [](const TestCommandLine* command, std::initializer_list<std::string_view> apis) {
        for (const std::string& option : command->options)
            for (std::string_view api : apis)
                if (option == api) return true;
        return false;
    };
    const bool gl = backend != rhi::Backend::Vulkan;
    for (const TestCommandLine* command : compute)
        if (gl ? names(command, {"-gl"}) : names(command, {"-vk", "-vulkan"})) return command;
    for (const TestCommandLine* command : compute)
        if (names(command, {"-vk", "-vulkan"})) return command;
    for (const TestCommandLine* command : compute) {
        bool anyApi = false;
        for (const std::string& option : command->options) anyApi = anyApi || isApiOption(option);
        if (!anyApi) return command;
    }
    return compute[0];
}

Result<HarnessSettings> harnessSettingsOf(const TestCommandLine& command) {
    HarnessSettings settings;
    auto fail = [&](const std::string& message) {
        return makeError(command.location.text() + ": error: //TEST:" + command.command + ": " + message);
    };
    // COMPARE_COMPUTE_EX(filecheck-buffer=BUF): the arguments of the command, comma-separated.
    std::string_view arguments = command.commandArguments;
    while (!arguments.empty()) {
        size_t comma = arguments.find(',');
        std::string_view argument = arguments.substr(0, comma);
        while (!argument.empty() && argument.front() == ' ') argument.remove_prefix(1);
        while (!argument.empty() && argument.back() == ' ') argument.remove_suffix(1);
        if (argument.starts_with("filecheck-buffer=")) {
            settings.fileCheckPrefix = std::string(argument.substr(17));
            if (settings.fileCheckPrefix.empty()) return fail("filecheck-buffer= needs a prefix");
        }
        // Others (filecheck=, which checks a tool's own output, diag=, non-exhaustive, ...) are ignored, as
        // Slang's runner ignores the command options a command does not use.
        arguments = comma == std::string_view::npos ? std::string_view() : arguments.substr(comma + 1);
    }
    for (size_t i = 0; i < command.options.size(); ++i) {
        Result<bool> taken = takeHarnessOption(command.options, i, settings);
        if (!taken.ok()) return fail(taken.error().message);
        if (!taken.value())
            return fail("unknown option '" + command.options[i] +
                        "' (facet-run takes Slang's compute-test options; samples/facet-run/README.md lists them)");
    }
    return settings;
}

}  // namespace facet::run
