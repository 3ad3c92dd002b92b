#pragma once
// The lowering pass's shared state, split over LowerDecls.cpp (module structure), LowerExprs.cpp and
// LowerStmts.cpp.
#include <functional>
#include <map>
#include <optional>

#include "facet/compiler/lower/LowerToIr.h"
#include "facet/compiler/sema/Builtins.h"

namespace facet::compiler::lower {

using namespace facet::compiler::ast;
using ir::ExprOp;
using ir::StmtOp;

class Lowerer {
public:
    Lowerer(SemanticChecker& checker, DiagnosticSink& diagnostics)
        : m_checker(checker), m_types(checker.types()), m_diagnostics(diagnostics), m_module(std::make_unique<ir::Module>()) {}

    std::unique_ptr<ir::Module> run(const std::vector<ModuleDecl*>& modules);

    // ---- LowerDecls.cpp ---------------------------------------------------------------------------
    void collect(ContainerDecl& container, std::string prefix);
    void declareStruct(StructDecl& decl, const std::string& prefix);
    void declareFunction(CallableDecl& decl, Decl* owner, const std::string& prefix);
    void declareGlobal(VarDecl& decl, const std::string& prefix, ir::UniformGroup* group);
    // ---- LowerWitnesses.cpp ------------------------------------------------------------------------
    void buildWitnessTables();
    /// One table per interface (with its arguments) in the closure of each base `conformer` declares.
    void addTables(const Decl* conformer, Type* pattern, const std::vector<Type*>& bases);
    /// The leading generic arguments of a member function of `owner` called on a value of `ownerType`:
    /// the struct's arguments, the extension's parameters as matched against the type, or `This`.
    bool ownerArgs(const Decl* owner, Type* ownerType, std::vector<GenericArg>& out,
                   const std::vector<GenericArg>* ifaceArgs = nullptr);
    void lowerBody(ir::Function& function);
    std::vector<ir::GenericParam> genericsOf(GenericParamList* list);

    // ---- LowerExistentials.cpp: interface-typed values as tagged words, calls on them dispatched -------
    void lowerExistentials();
    /// `if (let x = o) then else`: { var o' = o; if (o'.hasValue) { var x = o'.value; then } else else }.
    ir::Stmt* lowerIfLet(IfStmt* stmt);
    static bool isOptionalType(const Type* t) {
        return t && t->kind == TypeKind::Resource && t->resource == ResourceKind::Optional;
    }

    // ---- LowerExprs.cpp ---------------------------------------------------------------------------
    ir::Expr* lowerExpr(Expr* expr);
    /// `expr` converted to `to` (explicit Convert/Splat); unchanged when it already has that type.
    ir::Expr* coerce(ir::Expr* expr, Type* to);
    ir::Expr* lowerAs(Expr* expr, Type* to) { return coerce(lowerExpr(expr), to); }
    ir::Expr* lowerInit(Expr* init, Type* to);
    ir::Expr* zeroValue(Type* type, SourceLoc loc);
    ir::Expr* lowerName(Expr* expr, Decl* decl);
    ir::Expr* lowerMember(Expr* expr, Expr* base, Identifier member);
    ir::Expr* lowerCall(CallExpr* call);
    /// LowerCoreMethods.cpp: `a.add(b)`, `i.toInt()` ... (a core interface's requirement) as the builtin operation.
    ir::Expr* lowerCoreMethod(CallExpr* call, sema::CoreMethod method);
    ir::Expr* lowerBinary(BinaryExpr* expr);
    ir::Expr* lowerUnary(UnaryExpr* expr, bool discarded);
    ir::Expr* lowerAssign(AssignExpr* expr, bool discarded);
    // ---- LowerMatrixSwizzles.cpp: `m._m00`, `m._11_22` -----------------------------------------------
    bool isMatrixSwizzle(Expr* expr);
    ir::Expr* matrixElement(MemberExpr* expr, ir::Expr* matrix, uint32_t row, uint32_t col);
    ir::Expr* lowerMatrixSwizzle(MemberExpr* expr);
    /// `m._m00_m11 = v;` (or `+=` ...) as a statement: several elements stored one by one.
    ir::Stmt* lowerMatrixSwizzleStore(AssignExpr* assign);
    static Expr* stripParensOf(Expr* e) {
        while (auto* p = e->as<ParenExpr>()) e = p->inner;
        return e;
    }
    ir::Expr* thisRef(SourceLoc loc);
    ir::Expr* constInt(int64_t value, Type* type, SourceLoc loc);
    /// A compile-time integer as an IR value of `type`: a constant, or the arithmetic of GenericValues of an
    /// affine or IntExpr value (folded by specialization).
    ir::Expr* lowerIntVal(const IntVal& v, Type* type, SourceLoc loc);
    bool constantValue(Expr* expr, int64_t& value);

    // ---- LowerMembers.cpp: properties, subscripts (their accessors as member functions) ------------
    /// A read or write of a property or subscript: the expression, the member, its object (null: `this`).
    struct AccessorUse {
        Expr* at = nullptr;
        Decl* member = nullptr;
        Expr* base = nullptr;
        std::vector<Expr*> indices;
    };
    /// `s.p`, `p` inside its type, `s[i, j]` when they resolve to a property or subscript.
    std::optional<AccessorUse> accessorUse(Expr* expr);
    static std::string accessorFunctionName(const AccessorDecl& accessor);
    /// The parameters of a callable as lowered: an accessor's are its subscript's indices, then its value.
    static std::vector<ParamDecl*> loweredParams(const CallableDecl& decl);
    void declareAccessors(Decl& member, Decl* owner, const std::string& prefix);
    ir::Expr* accessorSelf(const AccessorUse& use);
    /// A call of accessor `key` (a requirement's through a witness) with the use's indices and `extra`.
    ir::Expr* callAccessor(const AccessorUse& use, Decl* key, std::vector<ir::Expr*> extra, Type* result);
    ir::Expr* lowerAccessorRead(const AccessorUse& use);
    /// `use = rhs`, `use op= rhs` (combine), ++/-- (combine, null rhs), or through an overloaded operator.
    ir::Expr* lowerAccessorWrite(const AccessorUse& use, Expr* whole, std::optional<BinaryOp> combine, Expr* rhs,
                                 const CallExpr* overloaded, bool discarded);
    ir::Expr* inlineRef(const AccessorUse& use, AccessorDecl& ref);
    /// Inside an inlined `ref` body: the caller's index for `param` (null when not inlining it), its object.
    ir::Expr* inlinedArgument(const Decl* param);
    ir::Expr* inlinedThis(SourceLoc loc);
    bool hasSideEffects(Expr* e);
    // ---- LowerByteAddress.cpp: `buffer.Load<T>(offset)`, `buffer.Store<T>(offset, value)` ----------------
    /// T of a typed byte-address `method` call (the checker records it; null for the word forms).
    Type* typedByteAddressType(CallExpr* call, std::string_view method);
    ir::Expr* lowerTypedByteAddressLoad(CallExpr* call, Type* type);
    ir::Stmt* lowerTypedByteAddressStore(CallExpr* call, Type* type);
    ir::Expr* byteAddressOffset(ir::Expr* base, uint32_t word, SourceLoc loc);
    /// Visits the 32-bit leaves of a value of `type` in layout order; `path` makes a fresh access to the value.
    void forEachByteAddressLeaf(Type* type, const std::function<ir::Expr*()>& path,
                                const std::function<void(ir::Expr* leaf, Type* leafType)>& visit, SourceLoc loc);
    /// A value of `type` built from its leaves in layout order.
    ir::Expr* byteAddressValue(Type* type, const std::function<ir::Expr*(Type* leafType)>& nextLeaf, SourceLoc loc);
    /// The first property or subscript access without `ref` on the access path of `lvalue` (null: none).
    Expr* accessorInPath(Expr* lvalue);
    /// E0002 when `lvalue` would be written through an accessor that is not a `ref`; true when reported.
    bool rejectAccessorReference(Expr* lvalue, const char* what);
    /// Accessor functions made for a field that satisfies a property requirement.
    ir::Function* fieldAccessor(StructDecl& conformer, VarDecl& field, AccessorKind kind);
    void addAccessorWitnesses(ir::WitnessTable& table, StructDecl& conformer, Type* conformerType, Decl& requirement,
                              Decl& witness);
    struct InlineFrame {
        Expr* at = nullptr;
        Expr* base = nullptr;
        std::map<const Decl*, Expr*> args;
        InlineFrame* outer = nullptr;
    };
    InlineFrame* m_inline = nullptr;
    std::map<std::pair<const Decl*, AccessorKind>, ir::Function*> m_fieldAccessors;
    /// Set by statements that discard their expression's value (an assignment to a property needs that).
    bool m_discardValue = false;

    // ---- LowerInit.cpp ----------------------------------------------------------------------------
    /// The value a variable of `type` declared without an initializer starts with when Slang initializes it:
    /// a call of the struct's `__init()` (one callable without arguments), else its members' defaults.
    ir::Expr* defaultValue(Type* type, SourceLoc loc);
    // ---- LowerGenericDefaults.cpp: `T t;` and `T()` with T : IDefaultInitializable -------------------
    static bool isTypeParameter(const Type* t) {
        return t && (t->kind == TypeKind::GenericParam || t->kind == TypeKind::Associated || t->kind == TypeKind::This);
    }
    /// The default of type parameter `type` (a Construct typed T without operands: Ir.h's defaultInitOf).
    ir::Expr* genericDefault(Type* type, SourceLoc loc);
    /// When generic code asked for a default: every struct's default as a function (defaultInitOf).
    void buildDefaultInitializers();
    bool m_usesGenericDefaults = false;
    /// A struct's members each at its default (its field initializer, or its type's defaultValue), the base
    /// part by the base's defaultValue: what a constructor starts from and what `S()`, `{}` build.
    ir::Expr* memberDefaults(Type* structType, SourceLoc loc);
    /// True when defaultValue(type) does something (a constructor, a field default somewhere inside), so a
    /// declaration without an initializer must be given one.
    bool needsDefaultInit(Type* type, uint32_t depth = 0);
    /// The memberwise initializer: `count` leading members (the base's first) from `arg(i, type)`, the rest
    /// at their defaults.
    ir::Expr* memberwise(Type* structType, size_t count, const std::function<ir::Expr*(size_t, Type*)>& arg, SourceLoc loc);
    /// A field's default value (its initializer; else its type's defaultValue) in a value of `structType`.
    ir::Expr* fieldDefault(const ir::Field& field, Type* fieldType, Type* structType, SourceLoc loc);
    /// `e` (a struct deriving from `target`, at any depth) as its `target` part; null when it is not one.
    ir::Expr* upcast(ir::Expr* e, StructDecl* target);
    /// The types of a struct type's IR fields with its generic arguments substituted.
    std::vector<Type*> fieldTypes(Type* structType);
    /// A method of a base struct as the witness of a conformance of struct `s`: a function taking `s` as
    /// `this` that calls it on the base part.
    ir::Function* inheritedWitness(ir::Function* method, StructDecl& s, Type* conformer);
    bool m_inFieldDefault = false;  // lowering a field's default value: there is no `this`

    // ---- LowerStmts.cpp ---------------------------------------------------------------------------
    ir::Stmt* lowerStmt(Stmt* stmt);
    ir::Stmt* lowerStmtKind(Stmt* stmt);
    /// A loop or switch with what its labeled breaks need around it (LowerBreaks.cpp).
    ir::Stmt* lowerBreakable(Stmt* stmt);
    ir::Stmt* lowerBreak(BreakStmt* stmt);
    void lowerLocalDecl(Decl* decl, std::vector<ir::Stmt*>& out);

    // ---- shared -----------------------------------------------------------------------------------
    ir::Expr* newExpr(ExprOp op, Type* type, const Node& at);
    /// Reports a construct code generation cannot handle yet (E0002) and returns a placeholder of `type`.
    ir::Expr* unsupported(const Node& at, const std::string& what, Type* type);
    Type* typeOf(Decl* decl) { return decl->checked ? decl->checked->type : m_types.errorType(); }
    static std::string nameOf(const Decl* decl) { return std::string(decl->name.text()); }
    /// The struct declaration a (possibly generic) struct type or extension of one belongs to.
    StructDecl* structOf(Type* type) { return type && type->kind == TypeKind::Struct ? static_cast<StructDecl*>(type->decl) : nullptr; }
    int fieldIndex(StructDecl* decl, const Decl* field);

    SemanticChecker& m_checker;
    TypeContext& m_types;
    DiagnosticSink& m_diagnostics;
    std::unique_ptr<ir::Module> m_module;

    /// Structs and the extensions of each.
    std::vector<StructDecl*> m_structDecls;
    std::map<const Decl*, std::vector<ExtensionDecl*>> m_extensions;
    std::vector<ExtensionDecl*> m_extensionDecls;  // every extension whose methods are lowered

    // Per function being lowered.
    ir::Function* m_function = nullptr;
    std::map<const Decl*, uint32_t> m_params;
    std::map<const Decl*, ir::Local*> m_locals;
    ir::Local* m_constructed = nullptr;  // a constructor's result (its `this`)
    /// The loops and switches being lowered, outermost first. GLSL has no labeled break: `break outer;` sets
    /// the flag of `outer` and breaks; every breakable between it and `outer` is followed by a check of that
    /// flag that breaks again (`checks`).
    struct Breakable {
        Stmt* stmt = nullptr;
        ir::Local* flag = nullptr;        // set by a `break label;` from an inner breakable
        std::vector<ir::Local*> checks;   // flags to test right after this statement
    };
    std::vector<Breakable> m_breakables;
};

}  // namespace facet::compiler::lower
