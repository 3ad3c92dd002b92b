#include "RunOptions.h"

#include <iterator>

#include "Options.h"  // facetc's option table (compiler/driver)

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
           "  --filecheck PREFIX    check the output against the file's PREFIX: lines (FileCheck)\n"
           "  --ignore-test-lines   do not read the file's //TEST lines\n"
           "  --slang-text          print Slang's harness text (\"%X\" words; typed with -output-using-type),\n"
           "                        the default when the file's //TEST line is followed\n"
           "  --facet-words         print eight-digit words even then (-output-using-type still types)\n"
           "  -h, --help            this text\n"
           "Options of Slang's test harness: -output-using-type, -compute-dispatch X,Y,Z, -Xslang OPTION,\n"
           "-xslang OPTION, -compile-arg OPTION (OPTION goes to the compiler); -compute, -shaderobj, -dx11,\n"
           "-dx12, -cpu, -cuda, -slang, -profile P, -render-features F, ... are accepted and change nothing.\n"
           "Any other option is one of facetc's (-matrix-layout-column-major, -warnings-disable IDS,\n"
           "-specialize ARGS, -O2, ...). samples/facet-run/README.md lists the //TEST_INPUT forms.\n";
}

Result<RunOptions> parseRunOptions(const std::vector<std::string>& arguments) {
    RunOptions options;
    for (size_t i = 0; i < arguments.size(); ++i) {
        std::string argument = arguments[i];
        if (argument.empty() || argument[0] != '-') {
            options.compilerArguments.push_back(argument);  // the input file, or the value of a facetc option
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
            options.entryPointGiven = true;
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
        } else if (argument == "--slang-text") {
            options.slangText = true;
        } else if (argument == "--facet-words") {
            options.facetWords = true;
        } else if (argument == "--ignore-test-lines") {
            options.ignoreTestLines = true;
        } else if (argument == "--filecheck") {
            Result<std::string> prefix = value();
            if (!prefix.ok()) return prefix.error();
            options.fileCheckPrefix = prefix.value();
        } else {
            Result<bool> taken = takeHarnessOption(arguments, i, options.harness);
            if (!taken.ok()) return taken.error();
            if (!taken.value()) {
                // facetc's option (and its value, if it takes one: the driver's table decides below).
                options.compilerArguments.push_back(arguments[i]);
            }
        }
    }
    if (!options.harness.entryPoint.empty()) {
        options.entryPoint = options.harness.entryPoint;
        options.entryPointGiven = true;
    }
    if (options.help) return options;
    // facetc's table tells options, their values and the input file apart.
    Result<compiler::driver::Options> parsed = compiler::driver::parseOptions(options.compilerArguments);
    if (!parsed.ok()) {
        if (parsed.error().message == "no input file") return makeError("no input file (see --help)");
        return makeError(parsed.error().message + " (facet-run's own options: see --help)");
    }
    if (parsed.value().inputFiles.size() != 1)
        return makeError("more than one input file: '" + parsed.value().inputFiles[0] + "' and '" +
                         parsed.value().inputFiles[1] + "'");
    options.inputFile = parsed.value().inputFiles[0];
    Result<CompilerSettings> settings = compilerSettings(options.compilerArguments);
    if (!settings.ok()) return settings.error();
    return options;
}

namespace {

/// Slang's warning ids have five digits (-Wno-41016); Facet's diagnostics have four, so such an option names
/// no Facet warning and disabling it changes nothing: it is dropped, with a note.
bool isSlangOnlyWarningOption(const std::string& argument) {
    if (!argument.starts_with("-Wno-")) return false;
    std::string id = argument.substr(5);
    return id.size() > 4 && id.find_first_not_of("0123456789") == std::string::npos;
}

// slangc options Slang's tests pass with -Xslang that only choose how Slang itself generates or checks code:
// they change no result of a program, so facet-run drops them with a note. (Options that change layouts or
// values, such as -fvk-use-scalar-layout or -zero-initialize, stay errors: facetc does not take them.)
constexpr const char* kSlangCodegenFlags[] = {"-emit-spirv-directly", "-fvk-use-entrypoint-name", "-validate-ir",
                                              "-ignore-capabilities", "-enable-experimental-passes"};
constexpr const char* kSlangCodegenOptionsWithValue[] = {"-capability"};

bool among(const char* const* begin, const char* const* end, const std::string& argument) {
    for (const char* const* name = begin; name != end; ++name)
        if (argument == *name) return true;
    return false;
}

}  // namespace

Result<CompilerSettings> compilerSettings(const std::vector<std::string>& allArguments) {
    std::vector<std::string> arguments;
    std::vector<std::string> dropped;
    for (size_t i = 0; i < allArguments.size(); ++i) {
        const std::string& argument = allArguments[i];
        if (isSlangOnlyWarningOption(argument) ||
            among(std::begin(kSlangCodegenFlags), std::end(kSlangCodegenFlags), argument)) {
            dropped.push_back(argument);
        } else if (among(std::begin(kSlangCodegenOptionsWithValue), std::end(kSlangCodegenOptionsWithValue), argument) &&
                   i + 1 < allArguments.size()) {
            dropped.push_back(argument + " " + allArguments[++i]);
        } else {
            arguments.push_back(argument);
        }
    }
    Result<compiler::driver::Options> parsed = compiler::driver::parseOptions(arguments);
    if (!parsed.ok()) return makeError("compiler options: " + parsed.error().message);
    const compiler::driver::Options& options = parsed.value();
    auto refuse = [](const char* option) {
        return makeError(std::string("compiler option ") + option +
                         " chooses facetc's outputs and does not apply to facet-run");
    };
    if (options.target) return refuse("-target");
    if (!options.outputFile.empty() || !options.entryPoints.empty()) return refuse("-o / -entry / -stage");
    if (options.emit != compiler::driver::EmitKind::None) return refuse("--emit / -E / -dump-ir");
    if (!options.reflectionJsonFile.empty()) return refuse("-reflection-json");
    if (!options.depfile.empty()) return refuse("-depfile");
    if (options.noCodegen) return refuse("-no-codegen");
    CompilerSettings settings;
    settings.searchPaths = options.includePaths;
    settings.defines = options.defines;
    settings.columnMajor = options.matrixLayout == compiler::driver::MatrixLayoutOption::ColumnMajor;
    settings.rowMajorGiven = options.matrixLayout == compiler::driver::MatrixLayoutOption::RowMajor;
    settings.warningsAsErrors = options.warningsAsErrors;
    settings.warningsAsErrorsCodes.assign(options.warningsAsErrorsCodes.begin(), options.warningsAsErrorsCodes.end());
    settings.disabledWarnings.assign(options.disabledWarnings.begin(), options.disabledWarnings.end());
    settings.specializationArguments = options.specializationArguments;
    settings.notes = options.warnings;
    for (const std::string& option : dropped)
        settings.notes.push_back(option + (option.starts_with("-Wno-")
                                               ? ": a Slang warning id (five digits), not one of Facet's; ignored"
                                               : ": chooses how Slang generates code; ignored"));
    return settings;
}

}  // namespace facet::run
