#include "RunOptions.h"

namespace facet::run {

std::string usageText() {
    return "usage: facet-run [options] FILE.slang\n"
           "Runs one thread group of a compute entry point and prints every buffer its //TEST_INPUT comments\n"
           "mark 'out', one 32-bit word per line in uppercase hexadecimal.\n"
           "\n"
           "  -vk                   run on Vulkan (the default)\n"
           "  -gl                   run on OpenGL 4.5 through EGL (gl-egl)\n"
           "  --backend NAME        vulkan, gl-egl or gl-osmesa\n"
           "  -entry NAME           the entry point (default computeMain)\n"
           "  -I DIR                a search path for import and #include\n"
           "  -D NAME[=VALUE]       a preprocessor macro\n"
           "  --no-validation       run without the Vulkan validation layer / GL debug output\n"
           "  --print-code          print the emitted shader on stderr\n"
           "  -h, --help            this text\n"
           "\n"
           "Directives: //TEST_INPUT:ubuffer(data=[...], stride=4):out,name=NAME, cbuffer(data=[...]):name=NAME,\n"
           "uniform(data=[...]):name=PATH, and //TEST_INPUT: set NAME = [out] ubuffer(...) | new Type{...}.\n";
}

Result<RunOptions> parseRunOptions(const std::vector<std::string>& arguments) {
    RunOptions options;
    for (size_t i = 0; i < arguments.size(); ++i) {
        std::string argument = arguments[i];
        if (argument.empty() || argument[0] != '-') {
            if (!options.inputFile.empty())
                return makeError("more than one input file: '" + options.inputFile + "' and '" + argument + "'");
            options.inputFile = argument;
            continue;
        }
        std::string glued;  // -Ishaders, -DNAME=1, --backend=gl-egl
        if ((argument.starts_with("-I") || argument.starts_with("-D")) && argument.size() > 2) {
            glued = argument.substr(2);
            argument = argument.substr(0, 2);
        } else if (size_t equals = argument.find('='); argument.starts_with("--") && equals != std::string::npos) {
            glued = argument.substr(equals + 1);
            argument = argument.substr(0, equals);
        }
        auto value = [&]() -> Result<std::string> {
            if (!glued.empty()) return glued;
            if (i + 1 >= arguments.size()) return makeError("option " + argument + " needs a value");
            return arguments[++i];
        };
        if (argument == "-h" || argument == "-help" || argument == "--help") {
            options.help = true;
        } else if (argument == "-vk" || argument == "-vulkan") {
            options.backend = rhi::Backend::Vulkan;
        } else if (argument == "-gl") {
            options.backend = rhi::Backend::GlEgl;
        } else if (argument == "--backend" || argument == "-backend") {
            Result<std::string> name = value();
            if (!name.ok()) return name.error();
            if (!rhi::parseBackend(name.value(), options.backend))
                return makeError("unknown backend '" + name.value() + "' (expected vulkan, gl-egl or gl-osmesa)");
        } else if (argument == "-entry" || argument == "--entry") {
            Result<std::string> name = value();
            if (!name.ok()) return name.error();
            options.entryPoint = name.value();
        } else if (argument == "-I") {
            Result<std::string> path = value();
            if (!path.ok()) return path.error();
            options.searchPaths.push_back(path.value());
        } else if (argument == "-D") {
            Result<std::string> define = value();
            if (!define.ok()) return define.error();
            size_t equals = define.value().find('=');
            if (equals == 0) return makeError("-D needs a macro name before '='");
            if (equals == std::string::npos)
                options.defines.emplace_back(define.value(), "1");
            else
                options.defines.emplace_back(define.value().substr(0, equals), define.value().substr(equals + 1));
        } else if (argument == "--no-validation") {
            options.validation = false;
        } else if (argument == "--print-code") {
            options.printCode = true;
        } else {
            return makeError("unknown option '" + arguments[i] + "' (see --help)");
        }
    }
    if (options.inputFile.empty() && !options.help) return makeError("no input file (see --help)");
    return options;
}

}  // namespace facet::run
