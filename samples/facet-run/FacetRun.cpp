// facet-run: compiles a compute .slang file with the Facet compiler for one backend, fills its parameters from
// the file's //TEST_INPUT comments (and follows its //TEST line, as Slang's harness does), dispatches the entry
// point and prints every `out` buffer (samples/facet-run/README.md has every form). Every failure is a message on
// stderr and exit status 1; validation messages from the backend (Vulkan validation layer, GL debug output)
// count as failures too, so a clean run is a correct one.
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>

#include "FileCheck.h"
#include "InputBinder.h"
#include "ProgramRunner.h"
#include "RunOptions.h"
#include "TestDirectives.h"
#include "WordPrinter.h"
#include "facet/compiler/Session.h"
#include "facet/rhi/Device.h"

namespace facet::run {
namespace {

Result<std::string> readFile(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return makeError("cannot open '" + path + "'");
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

/// How this run goes: the command line's options over those of the file's //TEST line for the backend.
struct RunPlan {
    HarnessSettings harness;
    bool slangText = false;  // print Slang's harness text (a //TEST line is followed, or --slang-text)
    std::string entryPoint;
    std::string fileCheckPrefix;
    CompilerSettings compiler;
};

Result<RunPlan> planRun(const RunOptions& options, const TestDirectives& directives) {
    RunPlan plan;
    const TestCommandLine* command =
        options.ignoreTestLines ? nullptr : chooseTestCommand(directives.commands, options.backend);
    if (command) {
        Result<HarnessSettings> fromLine = harnessSettingsOf(*command);
        if (!fromLine.ok()) return fromLine.error();
        plan.harness = fromLine.value();
        plan.slangText = true;  // a Slang test prints what Slang's harness prints, so its expected text compares
    }
    plan.slangText = (plan.slangText || options.slangText) && !options.facetWords;
    const HarnessSettings& given = options.harness;
    plan.harness.outputUsingType = plan.harness.outputUsingType || given.outputUsingType;
    if (given.hasDispatch) {
        plan.harness.dispatch = given.dispatch;
        plan.harness.hasDispatch = true;
    }
    plan.entryPoint = options.entryPointGiven || plan.harness.entryPoint.empty() ? options.entryPoint
                                                                                 : plan.harness.entryPoint;
    plan.fileCheckPrefix = options.fileCheckPrefix.empty() ? plan.harness.fileCheckPrefix : options.fileCheckPrefix;
    // The //TEST line's compiler arguments, then the command line's (which hold the input file).
    std::vector<std::string> arguments = plan.harness.compilerArguments;
    arguments.insert(arguments.end(), given.compilerArguments.begin(), given.compilerArguments.end());
    arguments.insert(arguments.end(), options.compilerArguments.begin(), options.compilerArguments.end());
    Result<CompilerSettings> compiler = compilerSettings(arguments);
    if (!compiler.ok()) {
        std::string where = command ? command->location.text() + ": " : std::string();
        return makeError(where + compiler.error().message);
    }
    plan.compiler = compiler.value();
    return plan;
}

/// One specialization argument written as text: a number is a generic value, anything else a type.
Result<compiler::SpecializationArg> specializationArg(compiler::Session& session, const compiler::Module& module,
                                                      const std::string& text, const std::string& where) {
    char* end = nullptr;
    long long number = std::strtoll(text.c_str(), &end, 10);
    if (!text.empty() && end == text.c_str() + text.size()) return compiler::SpecializationArg::ofValue(number);
    Result<compiler::TypeRef> type = session.findType(module, text);
    if (!type.ok()) return makeError(where + type.error().message);
    return compiler::SpecializationArg::ofType(type.value());
}

/// The compute program for the backend: SPIR-V for Vulkan, GLSL 450 core for GL, with its binding layout.
/// Specialization arguments go in Slang's order: the global ones, then the entry point's, then -specialize's.
Result<const compiler::CompiledProgram*> compile(compiler::Session& session, const RunOptions& options,
                                                 const RunPlan& plan, const TestDirectives& directives) {
    Result<compiler::Module*> module = session.loadModuleFromFile(options.inputFile);
    if (!module.ok()) return module.error();
    if (!directives.conformances.empty()) {
        const ConformanceDirective& first = directives.conformances[0];
        return makeError(first.location.text() + ": error: type_conformance " + first.derivedType + ":" +
                         first.baseType + ": the compiler's API takes no type conformances yet");
    }
    Result<compiler::EntryPointRef> entry =
        session.findEntryPoint(*module.value(), plan.entryPoint, compiler::Stage::Compute);
    if (!entry.ok()) return entry.error();
    compiler::ProgramRequest request;
    request.entryPoints.push_back(entry.value());
    for (const auto* list : {&directives.globalSpecializationArgs, &directives.entryPointSpecializationArgs})
        for (const SpecializationDirective& argument : *list) {
            Result<compiler::SpecializationArg> arg = specializationArg(
                session, *module.value(), argument.typeExpression, argument.location.text() + ": ");
            if (!arg.ok()) return arg.error();
            request.args.push_back(arg.value());
        }
    for (const std::string& text : plan.compiler.specializationArguments) {
        Result<compiler::SpecializationArg> arg =
            specializationArg(session, *module.value(), text, "-specialize " + text + ": ");
        if (!arg.ok()) return arg.error();
        request.args.push_back(arg.value());
    }
    request.target = options.backend == rhi::Backend::Vulkan ? compiler::Target::Spirv : compiler::Target::GlslOpenGL;
    return session.compileProgram(request);
}

compiler::SessionDesc sessionDescOf(const RunOptions& options, const CompilerSettings& settings) {
    compiler::SessionDesc desc;
    desc.searchPaths = options.searchPaths;
    desc.searchPaths.insert(desc.searchPaths.end(), settings.searchPaths.begin(), settings.searchPaths.end());
    desc.defines = options.defines;
    desc.defines.insert(desc.defines.end(), settings.defines.begin(), settings.defines.end());
    if (settings.columnMajor) desc.defaultMatrixLayout = compiler::MatrixLayout::ColumnMajor;
    desc.warnings.allAsErrors = settings.warningsAsErrors;
    desc.warnings.asErrors.insert(settings.warningsAsErrorsCodes.begin(), settings.warningsAsErrorsCodes.end());
    desc.warnings.disabled.insert(settings.disabledWarnings.begin(), settings.disabledWarnings.end());
    return desc;
}

/// A device with the backend's own checking on; warnings and errors are collected for the verdict.
Result<std::unique_ptr<rhi::Device>> createDevice(const RunOptions& options, std::vector<std::string>& messages) {
    rhi::DeviceDesc desc;
    desc.backend = options.backend;
    desc.validation = options.validation;
    desc.onMessage = [&messages](rhi::MessageSeverity severity, std::string_view text) {
        if (severity == rhi::MessageSeverity::Info) return;
        messages.push_back(std::string(severity == rhi::MessageSeverity::Error ? "error: " : "warning: ") +
                           std::string(text));
    };
    return rhi::createDevice(desc);
}

Status run(const RunOptions& options) {
    Result<std::string> source = readFile(options.inputFile);
    if (!source.ok()) return source.error();
    Result<TestDirectives> directives = parseTestDirectives(options.inputFile, source.value());
    if (!directives.ok()) return directives.error();
    Result<RunPlan> plan = planRun(options, directives.value());
    if (!plan.ok()) return plan.error();
    for (const std::string& note : plan.value().compiler.notes) std::fprintf(stderr, "facet-run: warning: %s\n", note.c_str());

    compiler::Session session(sessionDescOf(options, plan.value().compiler));
    Result<const compiler::CompiledProgram*> program = compile(session, options, plan.value(), directives.value());
    if (!program.ok()) return program.error();
    if (options.printCode)
        for (const compiler::Kernel& kernel : program.value()->kernels) std::cerr << kernel.code << "\n";

    InputBinder binder(program.value()->bindings);
    for (const InputDirective& directive : directives.value().inputs) FACET_TRY(binder.apply(directive));
    FACET_TRY(binder.checkComplete());
    if (binder.outputs().empty())
        return makeError(options.inputFile + ": no //TEST_INPUT buffer is marked 'out': there is nothing to print");

    std::vector<std::string> messages;
    std::vector<OutputWords> outputs;
    {
        Result<std::unique_ptr<rhi::Device>> device = createDevice(options, messages);
        if (!device.ok())
            return makeError(std::string(rhi::backendName(options.backend)) + " device: " + device.error().message);
        Result<std::vector<OutputWords>> ran = runOnDevice(*device.value(), *program.value(), binder, options.inputFile,
                                                           plan.value().harness.dispatch);
        if (!ran.ok()) return makeError(std::string(rhi::backendName(options.backend)) + ": " + ran.error().message);
        outputs = std::move(ran.value());
    }  // the device is gone: messages about its destruction are in too
    if (!messages.empty()) {
        std::string all;
        for (const std::string& m : messages) all += "\n  " + m;
        return makeError(std::string(rhi::backendName(options.backend)) + " reported " +
                         std::to_string(messages.size()) + " validation message(s):" + all);
    }
    const bool usingType = plan.value().harness.outputUsingType;
    std::string slangText;  // what Slang's harness would print: the text FileCheck reads
    for (const OutputWords& out : outputs) slangText += formatSlangText(out.words, out.resource, usingType);
    if (usingType || plan.value().slangText) std::fputs(slangText.c_str(), stdout);
    else
        for (const OutputWords& out : outputs) std::fputs(formatWords(out.words).c_str(), stdout);
    if (!plan.value().fileCheckPrefix.empty())
        FACET_TRY(fileCheck(slangText, options.inputFile, source.value(), plan.value().fileCheckPrefix));
    return {};
}

}  // namespace
}  // namespace facet::run

int main(int argc, char** argv) {
    using namespace facet::run;
    facet::Result<RunOptions> options = parseRunOptions(std::vector<std::string>(argv + 1, argv + argc));
    if (!options.ok()) {
        std::fprintf(stderr, "facet-run: %s\n", options.error().message.c_str());
        return 1;
    }
    if (options.value().help) {
        std::fputs(usageText().c_str(), stdout);
        return 0;
    }
    facet::Status status = run(options.value());
    if (!status.ok()) {
        std::fprintf(stderr, "facet-run: %s\n", status.message().c_str());
        return 1;
    }
    return 0;
}
