#include "FrontEnd.h"

#include "EmitTarget.h"

#include "facet/compiler/Diagnostics.h"
#include "facet/compiler/Parser.h"
#include "facet/compiler/Preprocessor.h"
#include "facet/compiler/api/ModuleFinder.h"
#include "facet/compiler/ast/AstPrinter.h"
#include "facet/compiler/ir/IrPrinter.h"
#include "facet/compiler/ir/IrValidator.h"
#include "facet/compiler/lower/LowerToIr.h"
#include "facet/compiler/passes/Specialize.h"
#include "facet/compiler/sema/SemanticChecker.h"

#include <filesystem>
#include <map>

namespace facet::compiler::driver {

namespace {

std::string printTokens(const SourceManager& sources, const std::vector<Token>& tokens) {
    std::string out;
    for (const Token& token : tokens) {
        if (token.is(TokenKind::EndOfFile)) break;
        PresumedLoc where = sources.presume(token.loc);
        out += std::to_string(where.line) + ":" + std::to_string(where.column) + " " +
               std::string(tokenKindName(token.kind)) + " " + std::string(token.text) + "\n";
    }
    return out;
}

/// The token stream as text: a line break where a source line started, single spaces elsewhere.
std::string printPreprocessed(const std::vector<Token>& tokens) {
    std::string out;
    for (const Token& token : tokens) {
        if (token.is(TokenKind::EndOfFile)) break;
        if (!out.empty()) out += token.atStartOfLine() ? "\n" : " ";
        out += token.text;
    }
    if (!out.empty()) out += "\n";
    return out;
}

std::string specializationArgName(size_t index) { return "__facet_specialize_arg" + std::to_string(index); }

/// The -specialize arguments, read back from the declarations added for them.
std::vector<ast::GenericArg> specializationArgs(const ast::ModuleDecl& module, size_t count) {
    std::vector<ast::GenericArg> args(count);
    for (ast::Decl* d : module.members) {
        for (size_t i = 0; i < count; ++i) {
            if (d->name.text() != specializationArgName(i) || !d->checked) continue;
            if (d->is<ast::TypeAliasDecl>()) {
                args[i].type = d->checked->type;
                if (args[i].type && args[i].type->kind == ast::TypeKind::TypeOf) args[i].type = args[i].type->element;
            } else {
                args[i].value = d->checked->value;
            }
        }
    }
    return args;
}

/// --emit=ir: the lowered module, or with -entry the specialized kernel of each entry point.
std::string emitIr(const Options& options, std::vector<ast::ModuleDecl*> modules, ast::ModuleDecl& main,
                   SemanticChecker& checker, DiagnosticSink& diagnostics) {
    modules.push_back(&main);  // imports first, the main module last
    std::unique_ptr<ir::Module> lowered = lowerToIr(modules, checker, diagnostics);
    auto validate = [&](const ir::Module& module, bool specialized, const std::string& what) {
        ir::ValidateOptions check;
        check.requireSpecialized = specialized;
        for (const std::string& problem : ir::validateModule(module, check))
            diagnostics.report(DiagCode::InternalError, SourceSpan{}, "invalid IR after " + what + ": " + problem);
    };
    validate(*lowered, false, "lowering");
    if (options.entryPoints.empty() || diagnostics.hasErrors()) return ir::printModule(*lowered);
    std::string out;
    const std::vector<ast::GenericArg> args = specializationArgs(main, options.specializationArguments.size());
    for (const EntryPointRequest& request : options.entryPoints) {
        ir::Function* entry = lowered->findFunction(request.name);
        if (!entry) {
            diagnostics.report(DiagCode::InternalError, SourceSpan{}, "no entry point named '" + request.name + "'");
            continue;
        }
        auto kernel = specializeEntryPoint(*lowered, *entry, entry->generics.empty() ? std::vector<ast::GenericArg>{} : args,
                                           checker, diagnostics);
        if (!kernel.ok()) continue;
        validate(*kernel.value(), true, "specialization");
        out += "// kernel " + request.name + "\n" + ir::printModule(*kernel.value());
    }
    return out;
}

}  // namespace

FrontEndResult runFrontEnd(const Options& options) {
    FrontEndResult result;
    SourceManager sources;
    DiagnosticSink diagnostics;
    auto file = sources.loadFile(options.inputFile);
    if (!file.ok()) {
        result.diagnostics = options.inputFile + ": error " + diagCodeName(DiagCode::CannotOpenFile) + ": " +
                             file.message() + "\n";
        return result;
    }
    PreprocessorOptions preprocessorOptions;
    preprocessorOptions.includePaths = options.includePaths;
    preprocessorOptions.defines = options.defines;
    Preprocessor preprocessor(sources, diagnostics, preprocessorOptions);
    std::vector<Token> tokens = preprocessor.preprocess(file.value());
    if (options.emit == EmitKind::Tokens) result.output = printTokens(sources, tokens);
    if (options.emit == EmitKind::Preprocessed) result.output = printPreprocessed(tokens);

    // -specialize: each argument becomes a declaration after the main module's own, so the checker resolves
    // it in the module's scope and reports a bad one with a location ("<-specialize>:1:20").
    const std::vector<std::string>& specialize = options.specializationArguments;
    if (!specialize.empty()) {
        std::string text;
        for (size_t i = 0; i < specialize.size(); ++i) {
            const std::string& arg = specialize[i];
            const bool isInteger = !arg.empty() && arg.find_first_not_of("0123456789") == std::string::npos;
            text += isInteger ? "static const int " + specializationArgName(i) + " = " + arg + ";\n"
                              : "typealias " + specializationArgName(i) + " = " + arg + ";\n";
        }
        FileId argsFile = sources.addFile("<-specialize>", text);
        Preprocessor argsPreprocessor(sources, diagnostics, preprocessorOptions);
        std::vector<Token> argTokens = argsPreprocessor.preprocess(argsFile);
        tokens.pop_back();  // the main file's end: the arguments follow its declarations
        tokens.insert(tokens.end(), argTokens.begin(), argTokens.end());
    }

    ast::AstContext context;
    if (options.emit == EmitKind::None || options.emit == EmitKind::Ast || options.emit == EmitKind::Ir) {
        ast::ModuleDecl* module = Parser(tokens, sources, diagnostics, context).parseModule();
        std::vector<std::filesystem::path> searchPath{std::filesystem::path(options.inputFile).parent_path()};
        searchPath.insert(searchPath.end(), options.includePaths.begin(), options.includePaths.end());
        ModuleFinder modules(sources, diagnostics, context, preprocessorOptions, std::move(searchPath));
        SemanticChecker checker(context, sources, diagnostics);
        checker.setModuleLoader([&modules](std::string_view name) { return modules.load(name); });
        checker.setIncludeLoader([&modules](std::string_view path, SourceLoc from) { return modules.loadPart(path, from); });
        checker.checkModule(*module);
        if (options.emit == EmitKind::Ast) {
            ast::AstPrintOptions print;
            print.typePrinter = [](const ast::Type& type) { return ast::typeName(&type); };
            result.output = printAst(*module, print);
        }
        if (options.emit == EmitKind::Ir && !diagnostics.hasErrors()) result.output = emitIr(options, modules.loaded(), *module, checker, diagnostics);
        if (options.target && options.emit == EmitKind::None && !diagnostics.hasErrors())
            result.output = emitTarget(options, modules.dependencyOrder(*module),
                                       specializationArgs(*module, options.specializationArguments.size()), checker, diagnostics);
    }
    result.diagnostics = formatDiagnostics(sources, diagnostics);
    result.succeeded = !diagnostics.hasErrors();
    return result;
}

}  // namespace facet::compiler::driver
