#pragma once
// Facet's compiler as a library: the services of the Slang paper's listing 9 (load a module, find an entry
// point and a type, get a type's layout, specialize a type, specialize an entry point to a kernel), used by
// facetc, facet-run and the RHI glue. docs/compiler-api.md describes it with examples.
//
// A Session owns everything it loads: sources, ASTs, the checker, the lowered IR and the caches of
// specialized kernels. Handles it returns (Module*, TypeRef, layouts) stay valid as long as the session.
// Errors come back as results whose message is the formatted diagnostics (`file:line:col: error E0123: ...`).
// Not thread-safe: one thread at a time per session.
#include <array>
#include <cstdint>
#include <memory>
#include <set>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "facet/common/Result.h"
#include "facet/common/ShaderStage.h"
#include "facet/compiler/layout/ProgramBindingLayout.h"
#include "facet/compiler/layout/VertexInputs.h"

namespace facet::compiler {

namespace ast {
struct ModuleDecl;
struct FuncDecl;
}  // namespace ast

/// What a kernel is compiled to.
enum class Target : uint8_t {
    Spirv,       // SPIR-V for Vulkan (through GLSL for Vulkan and glslang); Kernel::spirv and Kernel::code
    GlslVulkan,  // GLSL 450 for Vulkan (set/binding layouts, separate textures and samplers)
    GlslOpenGL,  // GLSL 450 core for OpenGL 4.5 (GL binding points, combined samplers)
};
const char* targetName(Target target);

/// The project's one stage enumeration (facet/common/ShaderStage.h; its name: shaderStageName).
using Stage = ShaderStage;

/// Which warnings are reported, and which of them count as errors (slangc's -warnings-as-errors and
/// -warnings-disable). Codes are the numbers of diagnostics (319 for E0319).
struct WarningPolicy {
    bool allAsErrors = false;
    std::set<int> asErrors;
    std::set<int> disabled;
};

/// How a matrix without a row_major/column_major modifier is laid out in memory (slangc's
/// -matrix-layout-row-major / -matrix-layout-column-major; column-major is Slang's default, row-major Facet's).
enum class MatrixLayout : uint8_t { ColumnMajor, RowMajor };

struct SessionDesc {
    std::vector<std::string> searchPaths;                       // for `import` and #include, after the file's folder
    std::vector<std::pair<std::string, std::string>> defines;   // -D NAME=VALUE for every file loaded
    WarningPolicy warnings;
    /// Facet's storage is row-major (docs/layout.md: each row of a floatRxC is one vector in memory, HLSL's
    /// row_major); ColumnMajor (Slang's own default, -matrix-layout-column-major) stores every matrix written
    /// without `row_major` column by column, in the layouts and the code alike.
    MatrixLayout defaultMatrixLayout = MatrixLayout::RowMajor;
};

/// A checked module of the session (a file and what it imports).
class Module {
public:
    const std::string& name() const { return m_name; }
    const std::string& path() const { return m_path; }
    ast::ModuleDecl* decl() const { return m_decl; }

private:
    friend class Session;
    std::string m_name;
    std::string m_path;
    ast::ModuleDecl* m_decl = nullptr;
};

/// A concrete or generic type known to the session (a checker type; pointer equality is type equality).
struct TypeRef {
    ast::Type* type = nullptr;
    explicit operator bool() const { return type != nullptr; }
    std::string name() const;  // as diagnostics spell it: "LightPair<PointLight,DirectionalLight>"
};

/// An entry point: a function with a [shader("...")] attribute (or named on the command line with a stage).
struct EntryPointRef {
    const Module* module = nullptr;
    ast::FuncDecl* decl = nullptr;
    Stage stage = Stage::Compute;
    std::string name;
    size_t genericParameterCount = 0;  // the arguments compileProgram needs for it
};

/// One generic argument: a type, or a value for `let N : int`.
struct SpecializationArg {
    TypeRef type;
    int64_t value = 0;
    bool isValue = false;
    static SpecializationArg ofType(TypeRef t) { return {t, 0, false}; }
    static SpecializationArg ofValue(int64_t v) { return {{}, v, true}; }
};

/// One stage of a compiled program.
struct Kernel {
    std::string entryName;
    Stage stage = Stage::Compute;
    std::string code;               // GLSL text (for Target::Spirv: the GLSL for Vulkan it was compiled from)
    std::vector<uint32_t> spirv;    // Target::Spirv only
    std::string ir;                 // the specialized IR as text, when CodeOptions::keepIr asked for it
    std::array<uint32_t, 3> numThreads = {1, 1, 1};  // compute only
    std::vector<layout::VertexInput> vertexInputs;   // vertex only: the inputs' locations and types
    // Where the time went (seconds), for benchmarks: specializing the IR, the target passes and GLSL emission,
    // and glslang's GLSL -> SPIR-V (Target::Spirv only).
    double specializeSeconds = 0;
    double emitSeconds = 0;
    double glslangSeconds = 0;
};

/// The entry points of one pipeline (a compute kernel, or a vertex and a fragment entry) and their generic
/// arguments: each entry's generic parameters in order, one entry after the other (a non-generic vertex entry
/// and forwardPass<M, L> take {M, L}).
struct CodeOptions {
    bool generateCode = true;   // false: check and lay out the program only (facetc -no-codegen): no kernels
    bool validateSpirv = true;  // run spirv-val on every SPIR-V kernel; a rejection is an internal error
    int optimizationLevel = 0;  // 0: none; 1-2: SPIRV-Tools' performance passes; 3: those, then its size passes
    bool debugInfo = false;     // #line in the GLSL (unless !lineDirectives), OpSource/OpLine in the SPIR-V
    bool lineDirectives = true;
    int spirvMinorVersion = 0;  // the SPIR-V version of Target::Spirv kernels is 1.spirvMinorVersion (0-6)
    bool keepIr = false;        // fill Kernel::ir with each entry's specialized IR (facetc --emit=ir)
};

struct ProgramRequest {
    std::vector<EntryPointRef> entryPoints;
    std::vector<SpecializationArg> args;
    Target target = Target::Spirv;
    CodeOptions code;
};

/// A specialization parameter of a program other than an entry point's own generic parameters: an
/// interface-typed shader parameter (a global, a ParameterBlock<I> / ConstantBuffer<I> global, a `uniform`
/// entry-point parameter; Slang's existential parameters) or a `type_param`. In the program's order: the
/// global ones in declaration order, then each entry point's.
struct SpecializationParamInfo {
    std::string name;                     // "gMaterial", or the type_param's name
    bool isTypeParam = false;
    std::vector<std::string> interfaces;  // the interface it is declared with (a type_param's bounds)
    int entryPoint = -1;                  // a uniform parameter of entry point i; -1: global
    std::string argument;                 // the concrete type it was specialized to; empty: unspecialized
};

/// A compiled program: its stages and the binding layout every stage agrees on. Fully specialized, except a
/// request without arguments that only lays the program out (CodeOptions::generateCode false): then its
/// unspecialized interface-typed parameters are in specializationParams only, not in the bindings.
struct CompiledProgram {
    Target target = Target::Spirv;
    std::vector<SpecializationParamInfo> specializationParams;
    std::vector<Kernel> kernels;
    layout::ProgramBindingLayout bindings;
    double lowerSeconds = 0;   // lowering the loaded modules to IR, when this request was the one that did it
    double layoutSeconds = 0;  // the program's binding layout
};

class Session {
public:
    explicit Session(SessionDesc desc = {});
    ~Session();
    Session(const Session&) = delete;
    Session& operator=(const Session&) = delete;

    /// Loads, preprocesses, parses and checks a file and everything it imports (each module once per session).
    Result<Module*> loadModuleFromFile(const std::string& path);
    /// `import name;` lookup (a.b -> a/b.slang) through the search paths.
    Result<Module*> loadModule(std::string_view name);
    /// A module from text in memory; `path` is the name diagnostics print.
    Result<Module*> loadModuleFromSource(std::string_view path, std::string_view source);

    /// Entry points of a module: functions marked [shader("vertex"|"fragment"|"compute")].
    std::vector<EntryPointRef> entryPoints(const Module& module) const;
    /// A function of the module by name, as an entry point of `stage` (for entries without [shader]).
    Result<EntryPointRef> findEntryPoint(const Module& module, std::string_view name, Stage stage);
    Result<EntryPointRef> findEntryPoint(const Module& module, std::string_view name);  // stage from [shader]

    /// A type written as in source, resolved in the scope of `module` (its imports included):
    /// "TexturedLambertian", "LightPair<PointLight, LightArray<PointLight, 4>>", "float4x4".
    Result<TypeRef> findType(const Module& module, std::string_view typeExpression);
    /// A generic struct applied to arguments ("LightArray" with {PointLight, 4}); bounds are checked.
    Result<TypeRef> specializeType(const Module& module, std::string_view genericName,
                                   const std::vector<SpecializationArg>& args);

    /// The layout of ParameterBlock<T> for a concrete T: std140 uniform data, slots with their Vulkan bindings
    /// and GL indices, GL combined pairs. It depends on T alone (the same before and after any specialization).
    Result<const layout::BlockBindingLayout*> parameterBlockLayout(TypeRef type);

    /// The specialization parameters of a program made of `entries` (ProgramRequest::args in this order):
    /// the global ones, then each entry's generic parameters: those it declares (isTypeParam, with their
    /// names) and its interface-typed uniform parameters.
    std::vector<SpecializationParamInfo> specializationParameters(const std::vector<EntryPointRef>& entries);

    /// Specializes the request's entry points, runs the target passes and emits code. Cached by the request's
    /// content (entry points by module path and name, arguments by type, target and code options).
    Result<const CompiledProgram*> compileProgram(const ProgramRequest& request);

    /// The IR lowered from every loaded module, as text (facetc --emit=ir without -entry); an invalid IR is an
    /// internal error.
    Result<std::string> loweredIrText();
    /// The warnings reported since the last call (loading, checking, compiling), formatted; then forgotten.
    /// Errors are not here: they come back in the failing call's result.
    std::string takeWarnings();
    /// Every file the session has read from disk (modules, `__include`d parts, `#include`d files), in the order
    /// read: the dependencies of what it compiled (facetc -depfile).
    std::vector<std::string> sourceFiles() const;

private:
    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

}  // namespace facet::compiler
