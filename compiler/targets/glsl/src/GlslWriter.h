#pragma once
// The GLSL writer's shared state, split by concern over GlslTypes.cpp (type names), GlslDecls.cpp (structs,
// globals, the stage interface), GlslBindings.cpp (uniform blocks, resources and their bindings per flavour),
// GlslStmts.cpp (functions, statements), GlslExprs.cpp (expressions and operators), GlslIntrinsics.cpp and
// GlslResourceCalls.cpp (HLSL intrinsics and resource methods in GLSL terms).
#include <algorithm>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "GlslNames.h"
#include "facet/compiler/passes/LegalizeEntryPoint.h"
#include "facet/compiler/passes/LegalizeResources.h"
#include "facet/compiler/targets/GlslEmitter.h"

namespace facet::compiler::targets {

using ast::ScalarKind;
using ast::TypeKind;
using ir::ExprOp;
using ir::StmtOp;

class GlslWriter {
public:
    GlslWriter(const ir::Module& module, const layout::ProgramBindingLayout& bindings,
               const passes::ResourceLegalization& resources, const passes::EntryInterface& interface,
               GlslFlavor flavor, ir::Stage stage, DiagnosticSink& diagnostics)
        : m_module(module),
          m_bindings(bindings),
          m_resources(resources),
          m_interface(interface),
          m_flavor(flavor),
          m_stage(stage),
          m_diagnostics(diagnostics) {}

    /// The whole shader; check failed() afterwards.
    std::string run();
    bool failed() const { return m_failed; }
    /// Set: statements are preceded by #line directives (GlslEmitOptions::lineOf).
    void setLineResolver(std::function<GlslSourceLine(SourceLoc)> lines) { m_lines = std::move(lines); }
    /// A #line directive for `at` when its line differs from the last one written.
    void lineDirective(SourceLoc at, std::string& out);

    // ---- shared -----------------------------------------------------------------------------------
    bool vulkan() const { return m_flavor == GlslFlavor::Vulkan; }
    /// Reports E0002 at `at` and returns a placeholder, so emission goes on and reports more.
    std::string unsupported(SourceLoc at, const std::string& what);
    /// E0002 for code that reaches ray tracing (`what`: "TraceRay", "RaytracingAccelerationStructure" ...).
    std::string rayTracingUnavailable(SourceLoc at, const std::string& what);
    std::string internalError(SourceLoc at, const std::string& what);
    /// A helper function emitted once before the functions (`facet_fmod` overloads ...).
    void needHelper(const std::string& key, const std::string& definition);
    void needExtension(const std::string& name) { m_extensions.insert(name); }
    /// Enables what a scalar of another width than 32 bits needs on this target; false (diagnosed, E0002)
    /// where the target has no such type.
    bool sizedScalar(ScalarKind kind, SourceLoc at);
    /// IRangedValue's `maxValue` / `minValue` of a scalar type, as a GLSL constant expression.
    std::string rangeLimit(const ir::Type* t, bool max, SourceLoc at);
    /// Wave and quad intrinsics as GL_KHR_shader_subgroup_* built-ins.
    std::string waveIntrinsic(const ir::Expr* e);
    /// The same on GL, where llvmpipe has GL_ARB_shader_ballot and GL_ARB_shader_group_vote but no
    /// GL_KHR_shader_subgroup: reductions and scans loop over the active lanes (GlslWaveGl.cpp).
    std::string waveIntrinsicGl(const ir::Expr* e);

    // ---- GlslTypes.cpp ------------------------------------------------------------------------------
    std::string typeName(const ir::Type* type, SourceLoc at);
    std::string scalarTypeName(ScalarKind kind, SourceLoc at);
    std::string vectorTypeName(ScalarKind kind, uint32_t size, SourceLoc at);
    /// Sampled texture / combined sampler / image type names: "texture2D", "usampler2D", "sampler2DShadow".
    std::string textureTypeName(const ir::Type* resource, const char* kind, bool shadow, SourceLoc at);
    std::string imageFormat(const ir::Type* image, SourceLoc at);

    // ---- GlslDecls.cpp ------------------------------------------------------------------------------
    void nameEverything();
    std::string structDecls();
    std::string globalDecls();
    std::string interfaceDecls();
    std::string structName(const ir::Type* type, SourceLoc at);
    std::string fieldName(const ir::Type* structType, uint32_t index, SourceLoc at);
    std::string globalName(const ir::Global* g) const;

    // ---- GlslBindings.cpp ---------------------------------------------------------------------------
    std::string bindingDecls();
    /// GL: the combined sampler for a (texture, sampler) use, declared on first use; the expression to
    /// sample through (`material_albedoMap_sampler`, `layers_tex_s[i]`).
    std::string combinedSampler(const ir::Expr* texture, const ir::Expr* sampler, bool shadow, SourceLoc at);

    // ---- GlslStmts.cpp ------------------------------------------------------------------------------
    std::string functionDecl(const ir::Function& f);
    void stmt(const ir::Stmt* s, int indent, std::string& out);

    // ---- GlslExprs.cpp ------------------------------------------------------------------------------
    std::string expr(const ir::Expr* e);
    /// `expr(e)` in parentheses unless it is a leaf, call or access (safe as an operand of any operator).
    std::string operand(const ir::Expr* e);
    std::string constant(const ir::Expr* e);
    std::string convert(const std::string& value, const ir::Type* from, const ir::Type* to, SourceLoc at);
    std::string splat(const std::string& scalar, const ir::Type* to, SourceLoc at);
    std::string zeroOf(const ir::Type* type, SourceLoc at);
    /// HLSL's signed `%` (the sign of the dividend), through a helper.
    std::string signedRemainder(const std::string& a, const std::string& b, const ir::Type* type, SourceLoc at);

    // ---- GlslIntegerMatrices.cpp --------------------------------------------------------------------
    /// Integer and bool matrices, which GLSL lacks: arrays of row vectors, with helpers for their operators.
    static bool isArrayMatrix(const ir::Type* t) {
        return t && t->kind == TypeKind::Matrix && t->scalar != ScalarKind::Float && t->scalar != ScalarKind::Double;
    }
    std::string arrayMatrixConstruct(const ir::Expr* e);
    std::string arrayMatrixBinary(ast::BinaryOp op, const std::string& a, const std::string& b, const ir::Type* type,
                                  SourceLoc at);
    std::string arrayMatrixMul(const ir::Expr* e);
    /// A write (assignment or ++/--) into a column_major field: the whole matrix or one element.
    bool writesTransposedField(const ir::Expr* lhs) const;
    /// A field holding an array of column_major matrices (each element stored transposed).
    bool isTransposedArrayField(const ir::Expr* e) const;
    /// The GLSL storage of a matrix kept transposed (a column_major field, or an element of an array of them);
    /// empty for any other expression.
    std::string transposedStorage(const ir::Expr* m);
    std::string imageCompoundStore(const ir::Expr* e);
    std::string transposedFieldStore(const ir::Expr* e);
    /// A column_major matrix field, stored transposed (GlslDecls.cpp) and read through transpose().
    bool isTransposedField(const ir::Expr* e) const;

    // ---- GlslIntrinsics.cpp -------------------------------------------------------------------------
    std::string intrinsic(const ir::Expr* e);
    /// A barrier or clip() as statements, or empty when `e` is something else.
    std::string statementIntrinsic(const ir::Expr* e);

    // ---- GlslLibraryIntrinsics.cpp ------------------------------------------------------------------
    /// sincos, modf, frexp, asuint(double, out, out), msad4, D3DCOLORtoUBYTE4, and/or, dot4add_*: empty
    /// when `e` is another intrinsic.
    std::string libraryIntrinsic(const ir::Expr* e);
    /// An intrinsic's `out` argument, passed to a GLSL `out` parameter (a storage image element cannot be).
    std::string outArgument(const ir::Expr* e);

    // ---- GlslResourceCalls.cpp ----------------------------------------------------------------------
    std::string resourceCall(const ir::Expr* e);
    /// `buffer[i]` / `image[p]` / `texture[p]` as an r-value; `assign` set: an image store of `*assign`.
    std::string resourceIndex(const ir::Expr* e, const ir::Expr* assign, const std::string* storedText = nullptr);

    const ir::Module& m_module;
    const layout::ProgramBindingLayout& m_bindings;
    const passes::ResourceLegalization& m_resources;
    const passes::EntryInterface& m_interface;
    GlslFlavor m_flavor;
    ir::Stage m_stage;
    DiagnosticSink& m_diagnostics;
    bool m_failed = false;

    NameTable m_names;
    std::map<const ir::Type*, std::string> m_structNames;
    std::map<const ir::Type*, std::vector<std::string>> m_fieldNames;
    std::map<const ir::Global*, std::string> m_globalNames;
    std::string m_looseInstance;  // the loose uniforms' block instance (`globals`)
    std::map<const ir::Global*, std::string> m_looseMemberNames;
    /// Loose uniforms of a type without data (a struct of methods only): no member of the block holds them,
    /// they are private globals of the shader.
    std::set<const ir::Global*> m_datalessLoose;
    std::map<const ir::Function*, std::string> m_functionNames;
    // Per function being written.
    const ir::Function* m_function = nullptr;
    std::vector<std::string> m_paramNames;
    std::map<const ir::Local*, std::string> m_localNames;

    std::set<std::string> m_extensions;
    uint32_t m_reportedWidths = 0;  // scalar kinds already diagnosed as missing on this target
    std::function<GlslSourceLine(SourceLoc)> m_lines;
    GlslSourceLine m_lastLine;
    std::vector<std::string> m_lineFiles;  // GL: #line's file numbers, 1-based
    std::vector<std::string> m_helperOrder;
    std::map<std::string, std::string> m_helpers;
    std::vector<std::string> m_combinedDecls;
    std::map<std::string, std::string> m_combinedNames;
};

}  // namespace facet::compiler::targets
