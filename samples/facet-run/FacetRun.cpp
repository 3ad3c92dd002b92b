// facet-run: compiles a compute .slang file with the Facet compiler for one backend, fills its parameters from
// the file's //TEST_INPUT comments, dispatches one thread group of the entry point and prints every `out`
// buffer, one 32-bit word per line (docs of the directives: TestDirectives.h). Every failure is a message on
// stderr and exit status 1; validation messages from the backend (Vulkan validation layer, GL debug output)
// count as failures too, so a clean run is a correct one.
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>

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

/// The compute program for the backend: SPIR-V for Vulkan, GLSL 450 core for GL, with its binding layout.
/// The program's specialization arguments, each a type resolved in the module's scope: the file's global ones,
/// then its entry point's (Slang's order). With `globalExistentialType` / `entryPointExistentialType` lines, those
/// give the interface-typed parameters (in order) and the specialization arguments the others.
Result<std::vector<compiler::SpecializationArg>> specializationArgs(compiler::Session& session,
                                                                    const compiler::Module& module,
                                                                    const compiler::EntryPointRef& entry,
                                                                    const TestDirectives& directives) {
    std::vector<std::string> texts;
    if (directives.globalExistentialTypes.empty() && directives.entryPointExistentialTypes.empty()) {
        texts = directives.globalSpecializationArgs;
        texts.insert(texts.end(), directives.entryPointSpecializationArgs.begin(),
                     directives.entryPointSpecializationArgs.end());
    } else {
        size_t next[4] = {0, 0, 0, 0};  // global args, global existentials, entry args, entry existentials
        const std::vector<std::string>* lists[4] = {&directives.globalSpecializationArgs, &directives.globalExistentialTypes,
                                                    &directives.entryPointSpecializationArgs,
                                                    &directives.entryPointExistentialTypes};
        for (const compiler::SpecializationParamInfo& p : session.specializationParameters({entry})) {
            const size_t which = (p.entryPoint >= 0 ? 2 : 0) + (p.isTypeParam ? 0 : 1);
            if (next[which] >= lists[which]->size())
                return makeError("no type is given for specialization parameter '" + p.name + "' (" +
                                 (which % 2 ? "an ExistentialType line" : "a SpecializationArg line") + ")");
            texts.push_back((*lists[which])[next[which]++]);
        }
        for (size_t i = 0; i < 4; ++i)
            if (next[i] != lists[i]->size())
                return makeError("more specialization types are given than the program has parameters for");
    }
    std::vector<compiler::SpecializationArg> args;
    for (const std::string& text : texts) {
        Result<compiler::TypeRef> type = session.findType(module, text);
        if (!type.ok()) return makeError("specialization argument '" + text + "': " + type.message());
        args.push_back(compiler::SpecializationArg::ofType(type.value()));
    }
    return args;
}

Result<const compiler::CompiledProgram*> compile(compiler::Session& session, const RunOptions& options,
                                                 const TestDirectives& directives) {
    Result<compiler::Module*> module = session.loadModuleFromFile(options.inputFile);
    if (!module.ok()) return module.error();
    Result<compiler::EntryPointRef> entry =
        session.findEntryPoint(*module.value(), options.entryPoint, compiler::Stage::Compute);
    if (!entry.ok()) return entry.error();
    Result<std::vector<compiler::SpecializationArg>> args = specializationArgs(session, *module.value(), entry.value(), directives);
    if (!args.ok()) return args.error();
    compiler::ProgramRequest request;
    request.entryPoints.push_back(entry.value());
    request.args = std::move(args.value());
    request.target = options.backend == rhi::Backend::Vulkan ? compiler::Target::Spirv : compiler::Target::GlslOpenGL;
    return session.compileProgram(request);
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

    compiler::SessionDesc sessionDesc;
    sessionDesc.searchPaths = options.searchPaths;
    sessionDesc.defines = options.defines;
    compiler::Session session(sessionDesc);
    Result<const compiler::CompiledProgram*> program = compile(session, options, directives.value());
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
        Result<std::vector<OutputWords>> ran =
            runOnDevice(*device.value(), *program.value(), binder, options.inputFile);
        if (!ran.ok()) return makeError(std::string(rhi::backendName(options.backend)) + ": " + ran.error().message);
        outputs = std::move(ran.value());
    }  // the device is gone: messages about its destruction are in too
    if (!messages.empty()) {
        std::string all;
        for (const std::string& m : messages) all += "\n  " + m;
        return makeError(std::string(rhi::backendName(options.backend)) + " reported " +
                         std::to_string(messages.size()) + " validation message(s):" + all);
    }
    for (const OutputWords& out : outputs) std::fputs(formatWords(out.words).c_str(), stdout);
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
