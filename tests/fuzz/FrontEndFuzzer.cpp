// The front-end fuzz target: the input bytes are a .slang file that goes through the preprocessor, the
// parser and the semantic checker, as facetc does it (compiler/driver/src/FrontEnd.cpp), all in memory.
// Diagnostics are formatted (so every location the front end reports is resolved) and discarded
// (FACET_FUZZ_PRINT=1 prints them, to see what an input does).
//
// The file system is virtual (SourceManager::addVirtualFile, disk access off), so `#include` and `import` are
// exercised without touching the disk:
// - /fuzz/main.slang is the input itself (so `#include "main.slang"` and `import main;` recurse);
// - a few fixed files: /fuzz/common.slang, /fuzz/include/defs.h (include path), the modules
//   /fuzz/shapes.slang and /fuzz/lib/math.slang (`import shapes;`, `import lib.math;`);
// - the input may add files of its own: a line `//@file NAME` starts the file /fuzz/NAME and ends the one
//   before it (the text before the first such line is the main file).
//
// Built two ways (tests/fuzz/CMakeLists.txt): with -fsanitize=fuzzer as the libFuzzer target
// facet_frontend_fuzzer (scripts/fuzz.sh, docs/fuzzing.md), and without it into the ctest
// facet_fuzz_regressions (RegressionMain.cpp), which runs this same function over tests/fuzz/regressions.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "facet/compiler/Diagnostics.h"
#include "facet/compiler/Parser.h"
#include "facet/compiler/Preprocessor.h"
#include "facet/compiler/SourceManager.h"
#include "facet/compiler/sema/SemanticChecker.h"

namespace {

using namespace facet::compiler;

constexpr const char* kRoot = "/fuzz/";
constexpr const char* kMainFile = "/fuzz/main.slang";

const char* const kCommon = R"(#pragma once
#define SQUARE(x) ((x) * (x))
#define CAT(a, b) a##b
#define STR(x) #x
#define VARIADIC(fmt, ...) fmt(__VA_ARGS__)
static const int kCommonSize = 4;
float3 commonScale(float3 v) { return v * SQUARE(2.0); }
)";

const char* const kDefs = R"(#ifndef FUZZ_DEFS_H
#define FUZZ_DEFS_H
#define FUZZ_COUNT 8
#define FUZZ_ENABLED 1
#if FUZZ_ENABLED && FUZZ_COUNT > 4
typedef float4 Color;
#endif
#endif
)";

const char* const kShapes = R"(module shapes;
interface IShape {
    float area();
    associatedtype Point;
}
struct Circle : IShape {
    typedef float2 Point;
    float radius;
    float area() { return 3.14159 * radius * radius; }
}
struct Box<T : IShape, let N : int> {
    T items[N];
    float total() { float sum = 0; for (int i = 0; i < N; ++i) sum += items[i].area(); return sum; }
}
)";

const char* const kMath = R"(import shapes;
#include "../common.slang"
interface IArith { This add(This other); static This zero(); }
struct Num : IArith { int v; Num add(Num o) { Num r; r.v = v + o.v; return r; } static Num zero() { Num r; r.v = 0; return r; } }
extension Circle { float diameter() { return 2 * radius; } }
T sum<T : IArith>(T a, T b) { return a.add(b); }
float lengthSquared(float3 v) { return dot(v, v); }
)";

/// Loads `import`ed modules from the virtual file system: preprocessed and parsed once each, into the
/// shared AST context (as the driver's ModuleFinder does, minus the search path).
class VirtualModules {
public:
    VirtualModules(SourceManager& sources, DiagnosticSink& diagnostics, ast::AstContext& context,
                   const PreprocessorOptions& options)
        : m_sources(sources), m_diagnostics(diagnostics), m_context(context), m_options(options) {}

    ast::ModuleDecl* load(std::string_view name) {
        auto cached = m_modules.find(std::string(name));
        if (cached != m_modules.end()) return cached->second;
        std::string relative(name);
        if (relative.find(".slang") == std::string::npos) {
            for (char& c : relative)
                if (c == '.') c = '/';
            relative += ".slang";
        }
        ast::ModuleDecl* module = nullptr;
        std::string path = relative.starts_with('/') ? relative : kRoot + relative;
        if (m_sources.fileExists(path)) {
            auto file = m_sources.loadFile(path);
            if (file.ok()) {
                Preprocessor preprocessor(m_sources, m_diagnostics, m_options);
                m_tokens.push_back(std::make_unique<std::vector<Token>>(preprocessor.preprocess(file.value())));
                module = Parser(*m_tokens.back(), m_sources, m_diagnostics, m_context).parseModule();
            }
        }
        m_modules.emplace(std::string(name), module);
        return module;
    }

private:
    SourceManager& m_sources;
    DiagnosticSink& m_diagnostics;
    ast::AstContext& m_context;
    PreprocessorOptions m_options;
    std::map<std::string, ast::ModuleDecl*> m_modules;
    std::vector<std::unique_ptr<std::vector<Token>>> m_tokens;  // the ASTs view their token texts' storage
};

/// Splits the input at lines `//@file NAME` into the main file and extra virtual files.
void addInputFiles(SourceManager& sources, std::string_view input) {
    constexpr std::string_view kMarker = "//@file ";
    std::string name = "main.slang";
    size_t start = 0;
    size_t pos = 0;
    while (pos <= input.size()) {
        size_t end = input.find('\n', pos);
        if (end == std::string_view::npos) end = input.size();
        std::string_view line = input.substr(pos, end - pos);
        if (line.starts_with(kMarker)) {
            sources.addVirtualFile(kRoot + name, std::string(input.substr(start, pos - start)));
            name = std::string(line.substr(kMarker.size()));
            while (!name.empty() && (name.back() == '\r' || name.back() == ' ')) name.pop_back();
            if (name.empty()) name = "unnamed.slang";
            start = end + 1 <= input.size() ? end + 1 : input.size();
        }
        pos = end + 1;
    }
    sources.addVirtualFile(kRoot + name, std::string(input.substr(std::min(start, input.size()))));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    if (size > (1u << 20)) return -1;  // a megabyte of source is plenty; larger inputs only slow the search
    std::string_view input(reinterpret_cast<const char*>(data), size);

    SourceManager sources;
    sources.setDiskAccess(false);
    sources.addVirtualFile("/fuzz/common.slang", kCommon);
    sources.addVirtualFile("/fuzz/include/defs.h", kDefs);
    sources.addVirtualFile("/fuzz/shapes.slang", kShapes);
    sources.addVirtualFile("/fuzz/lib/math.slang", kMath);
    addInputFiles(sources, input);  // after the fixed files: the input may replace them

    DiagnosticSink diagnostics;
    PreprocessorOptions options;
    options.includePaths = {"/fuzz/include"};
    options.defines = {{"FUZZ_DEFINE", "1"}, {"FUZZ_FN(x)", "(x + 1)"}};
    // The expansion limits sixteen times lower than the defaults: the same checks, reached in a fraction of
    // the 10-s timeout under the sanitizers (at the defaults an input at the limit takes seconds there, and
    // is not a hang).
    options.maxTokensPerExpansion = 1u << 16;
    options.maxExpandedTokens = 1u << 20;
    // A file that includes itself twice doubles per level: 50 copies (not 10,000) keep such an input near a
    // megabyte of source, which the sanitizers check within the timeout.
    options.maxIncludes = 50;

    auto mainFile = sources.loadFile(kMainFile);
    if (!mainFile.ok()) return 0;
    Preprocessor preprocessor(sources, diagnostics, options);
    std::vector<Token> tokens = preprocessor.preprocess(mainFile.value());

    ast::AstContext context;
    ast::ModuleDecl* module = Parser(tokens, sources, diagnostics, context).parseModule();
    VirtualModules modules(sources, diagnostics, context, options);
    SemanticChecker checker(context, sources, diagnostics);
    checker.setModuleLoader([&modules](std::string_view name) { return modules.load(name); });
    checker.checkModule(*module);

    std::string text = formatDiagnostics(sources, diagnostics);
    static const bool print = std::getenv("FACET_FUZZ_PRINT") != nullptr;  // to see what an input does
    if (print) std::fprintf(stderr, "%s", text.c_str());
    return 0;
}
