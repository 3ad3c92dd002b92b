#pragma once
// The checker's internals, shared by its source files: SemanticChecker.cpp (passes, scopes, diagnostics),
// Lookup.cpp (name and member lookup, extensions, conformance tests), ResolveTypes.cpp (type expressions,
// constants, generic application), CheckDecls.cpp, Conformance.cpp, CheckExprs.cpp, CheckCalls.cpp and
// CheckStmts.cpp.
#include <deque>
#include <map>
#include <set>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "facet/compiler/sema/Builtins.h"
#include "facet/compiler/sema/Conversions.h"
#include "facet/compiler/sema/CoreMethods.h"
#include "facet/compiler/sema/SemanticChecker.h"
#include "CoreInterfaces.h"

namespace facet::compiler::sema {

using namespace ast;

/// One level of name visibility: a module, namespace, aggregate body, generic parameter list, function or
/// block. Aggregate scopes (selfType set) find their names through member lookup on that type, so members
/// added by extensions and requirements inherited from bounds are visible unqualified too.
/// A declaration's visibility (Slang's access modifiers).
enum class Access : uint8_t { Private, Internal, Public };

struct Scope {
    Scope* parent = nullptr;
    /// Each name's declarations in declaration order. A map of lists, not a multimap: a multimap walks every
    /// equal key of a bucket, quadratic for thousands of overloads of one name (found by the fuzzer).
    std::unordered_map<std::string_view, std::vector<Decl*>> names;
    Type* selfType = nullptr;  // struct, interface, extension body: the type `this` has
    std::vector<UsingDecl*> usings;  // `using namespace ns;` here: ns's members are visible behind the scope's own
};

/// Declarations a name or member resolved to, with what maps the generic parameters of their declaration
/// context to the arguments they are seen with (a member of LightArray<PointLight, 4>, or of a bound).
struct Found {
    std::vector<Decl*> decls;
    Substitution subst;
    Type* builtinType = nullptr;         // `float3`, `Texture2D` ...
    const Intrinsic* intrinsic = nullptr;
    bool empty() const { return decls.empty() && builtinType == nullptr && intrinsic == nullptr; }
};

/// What the callee of a call denotes.
struct Callee {
    enum class Kind : uint8_t { Error, Functions, Intrinsic, ResourceMethod, Construct, ArrayCount, CoreMethod };
    Kind kind = Kind::Error;
    std::vector<Decl*> functions;
    Substitution subst;
    const Intrinsic* intrinsic = nullptr;
    /// ResourceMethod: the resource; Construct: the type constructed; ArrayCount: the array; CoreMethod: `this`.
    Type* type = nullptr;
    std::string_view name;
    std::vector<GenericArg> explicitArgs;
    bool hasExplicitArgs = false;
    Decl* value = nullptr;  // a variable named as the callee (its type's `operator()` is called)
};

class Checker {
public:
    Checker(AstContext& context, const SourceManager& sources, DiagnosticSink& diagnostics);

    void checkModule(ModuleDecl& module);
    ModuleLoader loader;
    ModuleLocator locator;
    void ignoreAccessIn(const ModuleDecl& module) { m_unrestricted.insert(&module); }
    IncludeLoader includeLoader;
    // ---- Modules.cpp -----------------------------------------------------------------------------
    /// The files of the module whose primary file is `primary`: it and those it `__include`s (transitively,
    /// each once), in include order; diagnoses missing files and parts that implement another module.
    std::vector<ModuleDecl*> moduleFiles(ModuleDecl& primary);
    /// Checks the modules the files of `module` import (each once) and returns a scope holding their
    /// declarations (null when there are none).
    Scope* importScope(ModuleDecl& module, const std::vector<ModuleDecl*>& files);
    /// The module an import names (through the locator or the loader), diagnosing one not found and a file
    /// that is a part of another module; null then.
    ModuleDecl* findImported(const ImportDecl* imp);
    // ---- Access.cpp: public / internal / private ----------------------------------------------------
    /// Records which module the files and root scope belong to, whether it is a legacy module (everything
    /// public), and diagnoses misplaced access modifiers.
    void noteModuleFiles(ModuleDecl& primary, const std::vector<ModuleDecl*>& files, Scope* root);
    ModuleDecl* moduleOfDecl(const Decl* decl) const;
    ModuleDecl* moduleOfScope(const Scope* at) const;
    Access accessOf(const Decl* decl) const;
    /// The type whose code sees a private member (for an extension's member, the extended type).
    const Decl* privateOwner(const Decl* member);
    /// Whether `decl` may be named from the current scope.
    bool isAccessible(const Decl* decl);
    /// Diagnoses a use of `decl` at `at` that its access does not allow (once per expression).
    void checkAccess(const Expr& at, Decl* decl);
    std::string moduleName(const ModuleDecl* module) const;

    TypeContext types;
    /// Where the checker records what an expression resolved to: the expression's own slot.
    /// Recording a resolution also checks that the declaration is accessible there (Access.cpp).
    struct ResolvedSlot {
        Checker* checker;
        Expr* expr;
        void operator=(Decl* decl);
    };
    struct ResolvedSlots {
        Checker* checker;
        ResolvedSlot operator[](const Expr* e) { return {checker, const_cast<Expr*>(e)}; }
    } resolved{this};
    std::unordered_map<const CallExpr*, std::vector<GenericArg>> callGenericArgs;
    std::unordered_map<const CallExpr*, const Intrinsic*> callIntrinsics;

    // ---- SemanticChecker.cpp: passes, scopes, diagnostics ------------------------------------------
    DeclInfo& info(Decl* decl);
    Scope* pushScope(Type* selfType = nullptr);
    void popScope();
    void declare(Scope* scope, Decl* decl);
    Diagnostic& error(DiagCode code, const Node& at, std::string message);
    Diagnostic& error(DiagCode code, SourceSpan span, std::string message);
    SourceSpan nameSpan(const Decl* decl) const { return {decl->name.loc, uint32_t(decl->name.text().size())}; }
    void collect(ContainerDecl* container, Scope* scope);
    /// Resolves the targets of the extensions collected since `first` and attaches each to its target.
    void attachExtensions(size_t first);
    void collectGenerics(GenericParamList* generics, Scope* scope);
    /// Type of `this` inside an aggregate: the struct applied to its own parameters, `This` for an interface.
    Type* selfTypeOf(AggregateDecl* decl);

    // ---- SpecializationParams.cpp -----------------------------------------------------------------
    /// The type a variable or parameter is checked as: `declared`, except for an interface-typed shader
    /// parameter (a global, a `uniform` entry-point parameter, ParameterBlock<I> / ConstantBuffer<I>), which
    /// gets a generic type parameter of its own bounded by the interface (its `parent` is `var`).
    Type* shaderParameterType(VarDeclBase* var, Type* declared);

    // ---- Lookup.cpp ------------------------------------------------------------------------------
    Found lookupName(std::string_view name);
    /// A written name: `::name` is looked up from the module's scope (Slang's global scope), others from here.
    Found lookupName(const NameExpr* name);
    Found lookupMember(Type* type, std::string_view name);
    /// Adds the default bodies of requirements named `name` of the interfaces struct `type` conforms to.
    void addDefaultImplementations(Type* type, std::string_view name, Found& found);
    /// `name` among the members of the namespaces that the `using`s of scope `at` name.
    Found lookupThroughUsings(Scope* at, std::string_view name);
    /// The extensions of struct or interface `target` (none: an empty list; nothing is inserted).
    const std::vector<ExtensionDecl*>& extensionsOf(const Decl* target) const {
        static const std::vector<ExtensionDecl*> kNone;
        auto it = m_extensions.find(target);
        return it == m_extensions.end() ? kNone : it->second;
    }
    // ---- Extensions.cpp --------------------------------------------------------------------------
    /// An extension that applies to a type, with the arguments its generic parameters take there.
    struct AppliedExtension {
        ExtensionDecl* ext = nullptr;
        std::vector<GenericArg> args;
    };
    /// The extensions that apply to `type`: of its struct (those whose pattern and bounds it meets), of
    /// builtin types, and blanket extensions whose bounds it satisfies.
    std::vector<AppliedExtension> extensionsFor(Type* type);
    /// True when `ext` applies to `subject`; `matched` gets the arguments of the extension's parameters.
    bool extensionApplies(ExtensionDecl* ext, Type* subject, std::vector<GenericArg>* matched);
    bool isBlanketExtension(const ExtensionDecl* ext);
    /// E0411 when `type` gets `iface` from two extensions of the same specificity (and not from itself).
    bool checkConformanceUnique(Type* type, InterfaceDecl* iface, const Node& at);
    /// Maps the extension's generic parameters to the arguments it applies with.
    void addExtensionArgs(const AppliedExtension& applied, Substitution& subst);
    /// checkBounds without diagnostics (bounds, where clauses and type equalities).
    bool boundsHold(GenericParamList* generics, const Substitution& subst);
    // ---- WhereClauses.cpp ------------------------------------------------------------------------
    /// The where clauses whose subject is `type` (an associated type of a generic parameter).
    void constraintsOn(Type* type, std::vector<GenericConstraintDecl*>& out);
    /// Adds the bounds where clauses give associated type `type` (`where T.Item : IPrice`).
    void addConstraintBounds(Type* type, std::vector<Type*>& bases);
    /// The type `where type == X` makes `type` equal to, or null.
    Type* equalityFor(Type* type);
    /// Interfaces `type` is known to conform to (declared, from extensions, inherited, from bounds).
    void conformances(Type* type, std::vector<InterfaceDecl*>& out);
    bool conformsTo(Type* type, InterfaceDecl* interface);
    // ---- Existentials.cpp: interface-typed values ----
    /// The cost of converting `from` to the interface type `to` (an existential value, which Slang boxes):
    /// the same interface, or a concrete type conforming to it; kNoConversion otherwise.
    int existentialCost(Type* from, Type* to);
    /// conversionCost, with the conversions to interface-typed values added.
    int valueConversionCost(Type* from, Type* to);
    /// `v is T` / `v as T`: the value's type must be an interface (or a generic) and T a conforming type.
    Type* checkTypeTest(TypeTestExpr* test);
    static bool isOptional(const Type* t) { return t->kind == TypeKind::Resource && t->resource == ResourceKind::Optional; }
    /// The type of `none`: Optional<void>, which converts to every Optional<T>.
    Type* noneType() { return types.resource(ResourceKind::Optional, types.voidType()); }
    /// `o.hasValue` (bool) and `o.value` (T) of an Optional<T>.
    Type* optionalMember(Type* optional, Identifier member);
    /// `o == none` / `o != none` (either order): bool; anything else on an Optional is diagnosed.
    Type* checkOptionalComparison(BinaryExpr* e, Type* a, Type* b);
    /// `if (let x = o) then else`: o an Optional<T>; x, of type T, is visible in `then` only.
    void checkIfLet(IfStmt* s);
    /// True when one of the bounds `type` is known by failed to resolve (it was diagnosed): what the type
    /// can do is unknown, so nothing more is reported about it.
    bool hasErrorBound(Type* type);
    void interfaceClosure(InterfaceDecl* interface, std::vector<InterfaceDecl*>& out);
    /// For an applied generic interface (`IGen<float>`), maps its parameters to its arguments in `subst`,
    /// and those of the generic interfaces it inherits, so its requirements are seen substituted.
    void addInterfaceArgs(Type* interface, Substitution& subst, uint32_t depth = 0);
    /// addInterfaceArgs for each interface bound or conformance of `type`.
    void addBoundArgs(Type* type, Substitution& subst);
    /// `type` after substitution, with associated types of concrete types replaced by their definitions.
    Type* substitute(Type* type, const Substitution& subst);
    Type* normalize(Type* type);

    // ---- ResolveTypes.cpp ------------------------------------------------------------------------
    /// The type a type expression denotes (error type, diagnosed, when it denotes none).
    Type* resolveType(Expr* expr);
    /// The type an expression denotes when it is a type, or null (no diagnostic) when it is not.
    Type* tryResolveType(Expr* expr);
    Type* tryResolveTypeImpl(Expr* expr);
    /// The namespace `a`, `a::b` or `a.b` names (null when it names no namespace).
    Decl* namespaceNamed(Expr* expr);
    Type* typeOfTypeDecl(Decl* decl, const Substitution& subst);
    Type* applyGeneric(Decl* decl, const std::vector<GenericArg>& args, const Node& at);
    /// A generic struct named without arguments whose parameters all have defaults: applied to them (null
    /// otherwise, and inside the struct, where the bare name is its own type).
    Type* applyAllDefaults(Decl* decl, const Node& at);
    bool evalInt(Expr* expr, IntVal& out, bool diagnose);
    GenericArg resolveGenericArg(Expr* expr, bool wantValue);
    Substitution genericSubst(GenericParamList* generics, const std::vector<GenericArg>& args);
    /// True when every argument satisfies its parameter's bounds; diagnoses the first that does not.
    bool checkBounds(GenericParamList* generics, const Substitution& subst, const Node& at);

    // ---- CheckDecls.cpp --------------------------------------------------------------------------
    void resolveHeader(Decl* decl);
    void checkDecl(Decl* decl);
    /// Attribute arguments are literals or free-standing words (`[domain("tri")]`, `[numthreads(8, 8, 1)]`):
    /// they are typed, but a word that names nothing is no error.
    /// `target` is the declaration the attributes are written on (null for a statement's).
    void checkAttributes(ArenaSpan<Attribute*> attributes, const Decl* target = nullptr);
    // ---- UserAttributes.cpp ------------------------------------------------------------------------
    /// `[__AttributeUsage(_AttributeTargets.X)]`: checks its argument (E0342); false for other attributes.
    bool checkAttributeUsage(Attribute* usage);
    /// `[Name(args)]` where `NameAttribute` is a user attribute struct: checks where it is written (E0344) and
    /// its arguments against the struct's fields (E0343). False when no such struct is in scope.
    bool checkUserAttribute(Attribute* attribute, const Decl* target);
    // ---- UnsupportedNames.cpp ----------------------------------------------------------------------
    /// An undeclared name that is a Slang core feature Facet lacks (`Ptr`, `Tuple` ...): reports E0002.
    bool reportUnsupportedName(const Node& at, std::string_view name);
    // ---- Reinterpret.cpp ---------------------------------------------------------------------------
    /// One 32-bit scalar leaf of a flattened type: its kind and (for the source value) how to read it.
    struct Leaf32 {
        ScalarKind kind;
        Expr* access = nullptr;
    };
    /// `reinterpret<T>(v)` where no user declaration named `reinterpret` is in scope.
    bool isReinterpretCall(const CallExpr* call);
    /// Checks the call and records its expansion (reinterpretExpansions); E0345 for what it cannot do.
    Type* checkReinterpret(CallExpr* call);
    bool reinterpretLeaves(Type* type, Expr* access, std::vector<Leaf32>& out, const Node& at, uint32_t depth);
    Expr* reinterpretExpr(Expr* base, const char* member);
    Expr* reinterpretCall(const char* function, Expr* arg);
    std::unordered_map<const CallExpr*, Expr*> reinterpretExpansions;
    void checkVarDecl(VarDeclBase* var);
    void checkCallableBody(CallableDecl* callable);
    /// The bodies of a property's or subscript's accessors: `get` returns the value type, `set` sees the
    /// new value as its parameter (or as the implicit `newValue`), a subscript's indices are in scope.
    void checkAccessors(Decl* owner, ArenaSpan<AccessorDecl*> accessors, Type* valueType);
    Scope* scopeOf(const Decl* decl);
    // ---- ControlFlow.cpp -------------------------------------------------------------------------
    /// Warns when control may reach the end of `fn`'s body and its result type is not void.
    void checkReachesEnd(CallableDecl* fn, Type* resultType);

    // ---- Conformance.cpp -------------------------------------------------------------------------
    void checkConformances(AggregateDecl* decl);
    /// True when `concrete` has a member satisfying `requirement` (`nearMiss`: one with its name only).
    bool findWitness(Type* concrete, Decl* requirement, const Substitution& subst, Decl*& nearMiss);

    // ---- CheckExprs.cpp --------------------------------------------------------------------------
    Type* checkExpr(Expr* expr);
    /// checkExpr, and a diagnostic when the expression denotes a type, a namespace or an unresolved function.
    Type* checkValue(Expr* expr);
    Type* checkExprInner(Expr* expr);
    Type* checkConditional(ConditionalExpr* expr);
    Type* checkCast(CastExpr* expr);
    /// The type of member `name` of a value or type of type `base` (diagnosed when there is none).
    Type* memberType(Type* base, Identifier member, const Expr& at);
    /// Checks `expr` and that it converts to `to` (diagnosed with `what`, "initializer", "argument" ...).
    Type* checkExprAs(Expr* expr, Type* to, const char* what);
    void requireConvertible(Expr* expr, Type* from, Type* to, const char* what);
    bool isLValue(Expr* expr);
    Type* checkMember(MemberExpr* expr);
    Type* checkSwizzle(MemberExpr* expr, Type* base);
    Type* checkBinary(BinaryExpr* expr);
    /// The type of binary `expr` with operands of types `a` and `b` (diagnosed when they do not fit).
    Type* binaryResultType(BinaryExpr* expr, Type* a, Type* b);
    Type* checkUnary(UnaryExpr* expr);
    Type* checkAssign(AssignExpr* expr);
    Type* checkIndex(IndexExpr* expr);
    Type* checkInitList(InitListExpr* expr, Type* target);
    Type* valueTypeOfDecl(Decl* decl, const Substitution& subst, const Node& at);

    // ---- CheckCalls.cpp --------------------------------------------------------------------------
    Type* checkCall(CallExpr* expr);
    Callee resolveCallee(Expr* callee);
    Type* callFunctions(CallExpr* expr, Callee& callee, const std::vector<Type*>& args);
    Type* callIntrinsic(CallExpr* expr, const Callee& callee, const std::vector<Type*>& args);
    Type* construct(CallExpr* expr, Type* type, const std::vector<Type*>& args);
    /// `arr.getCount()`: int, the element count of a sized array (a constant or a generic value parameter).
    Type* callArrayCount(CallExpr* expr, Type* array);
    // ---- ByteAddressAccess.cpp: `buffer.Load<T>(offset)`, `buffer.Store<T>(offset, value)` --------------
    /// The result type of a typed byte-address load or store (null when the call is not one: the word forms
    /// `Load(offset)`, `Store(offset, uint)` are ordinary resource methods).
    Type* checkTypedByteAddressAccess(CallExpr* expr, Callee& callee, const std::vector<Type*>& args);
    /// Why `type` cannot be read or written word by word (empty: it can).
    std::string byteAddressProblem(Type* type, uint32_t depth);
    bool unify(Type* param, Type* arg, GenericParamList* generics, Substitution& subst);

    // ---- CheckInit.cpp ---------------------------------------------------------------------------
    /// The `__init`s of a struct, its extensions' included.
    std::vector<Decl*> constructorsOf(StructDecl* decl);
    /// The struct a struct type inherits from, seen with the type's generic arguments (null when none).
    Type* baseStructOf(Type* structType);
    /// The parameters of the memberwise initializer Slang synthesizes for a struct without constructors: its
    /// base's (when the base has none either), then its own fields. False, with the base that has
    /// constructors in `blocking`, when there is no such initializer.
    bool memberwiseSlots(Type* structType, std::vector<Type*>& slots, Type*& blocking, uint32_t depth = 0);
    /// `S(args)` or `S s = {args}` for a struct: a call of its constructors when it has any, else its
    /// memberwise initializer.
    Type* constructStruct(CallExpr* expr, Type* type, const std::vector<Type*>& args);
    /// A call of `type`'s constructors with `args`, standing for an initializer list (or null after a
    /// diagnostic).
    CallExpr* constructorCallFor(InitListExpr* list, Type* type);
    void checkOutArguments(CallExpr* expr, CallableDecl* callee);
    /// Slang's ranking of two equally cheap overloads: < 0 when `a` is preferred, > 0 when `b` is, 0 for a tie.
    int compareCandidates(CallableDecl* a, CallableDecl* b);

    // ---- CheckMembers.cpp ------------------------------------------------------------------------
    /// `s[i, j]`, `s[i]`, `s[]` on a type with `__subscript`s (its own, an extension's, a base's, a bound's):
    /// overload resolution among them; null when the type has none.
    Type* checkSubscript(IndexExpr* expr, Type* base);
    /// E0337 when `expr` reads property or subscript `member`, which has no getter (not for an `=` target).
    void checkReadable(Expr* expr, Decl* member);
    /// Diagnoses `target` as not assignable with the reason found on its access path: a `let` value (E0335),
    /// a property or subscript without a setter (E0336), otherwise E0310 with `message`.
    void reportNotAssignable(Expr* target, const std::string& message);
    /// An operator applied to a struct operand: the operator functions declared for it (free, static members
    /// of the operand types, instance members of the first operand's type), resolved as a call that is
    /// recorded in operatorCalls; null when no operator function of that spelling exists.
    Type* checkOverloadedOperator(Expr* expr, std::string_view op, const std::vector<Expr*>& operands,
                                  const std::vector<Type*>& argTypes);
    /// E0339 for an operator overload with a parameter count its operator does not take.
    void checkOperatorDecl(FuncDecl* fn);
    /// The call an overloaded operator expression (binary, unary, compound assignment) resolved to.
    std::unordered_map<const Expr*, CallExpr*> operatorCalls;
    /// The target of the `=` being checked: it is written, so a property there needs no getter.
    Expr* assignTarget = nullptr;
    // ---- GenericMath.cpp: the core interfaces and what their bounds allow ------------------------------
    /// The core interface's declaration (made on first use, with its bases resolved).
    InterfaceDecl* coreDecl(CoreInterface c);
    InterfaceDecl* coreDeclNamed(std::string_view name);
    bool coreOf(const Decl* decl, CoreInterface& out) const;
    /// The core interfaces a builtin scalar or vector conforms to, added to `out`.
    void addBuiltinConformances(Type* type, std::vector<InterfaceDecl*>& out);
    /// The core interfaces `type` conforms to: a builtin's by the table, a type parameter's through its bounds.
    CoreSet coreSetOf(Type* type);
    /// The result of an operator on operands of one generic type that its core bounds provide; null otherwise.
    Type* genericBinary(BinaryExpr* expr, Type* a, Type* b);
    Type* genericUnary(UnaryExpr* expr, Type* t);
    /// True when a number converts explicitly to a generic T (T : IArithmetic) or T to a number.
    bool genericConvertible(Type* from, Type* to);
    /// The result of an elementwise intrinsic on arguments of one generic type its bounds allow; null otherwise.
    Type* genericIntrinsic(const Intrinsic& intrinsic, const std::vector<Type*>& args);
    /// `T.maxValue` / `T.minValue` (IRangedValue): the type of the value, or null.
    Type* rangedValue(Type* owner, std::string_view member);
    // ---- CoreMethodCalls.cpp: `a.add(b)`, `t.toInt()` (the core interfaces' requirement methods) ----------
    /// True (and `c` set) when `name` is a requirement method of a core interface that `owner` conforms to.
    bool coreMethodCallee(Type* owner, std::string_view name, Callee& c);
    Type* callCoreMethod(CallExpr* expr, const Callee& callee, const std::vector<Type*>& args);
    std::unordered_map<const CallExpr*, CoreMethod> coreMethodCalls;
    /// E0350 when a struct or extension declares a core interface that only builtin types can conform to.
    void checkCoreConformance(AggregateDecl* agg, uint32_t baseIndex, InterfaceDecl* iface);
    /// E0352 when `name` (undeclared) is one of the autodiff operators that request a derivative
    /// (`fwd_diff`, `bwd_diff`, `DifferentialPair` ...); false when it is none of them.
    bool reportDerivativeRequest(const Node& at, std::string_view name);

    // ---- CheckStmts.cpp --------------------------------------------------------------------------
    void checkStmt(Stmt* stmt);
    void checkStmtBody(Stmt* stmt);
    void checkCondition(Expr* condition);
    /// A condition of type `t` (checked already): a scalar, a one-component vector or an enum.
    void validateCondition(Expr* condition, Type* t);
    Type* checkComponentwiseConditional(ConditionalExpr* expr, Type* condition, Type* a, Type* b);

    // The function being checked and its loop nesting (for return and break).
    CallableDecl* currentFunction = nullptr;
    Type* currentReturnType = nullptr;
    uint32_t loopDepth = 0;
    uint32_t switchDepth = 0;
    std::vector<std::string_view> breakLabels;  // labels of the enclosing loops and switches, outermost first
    Scope* scope = nullptr;
    /// checkExpr's recursion: the parser bounds real nesting (256), but postfix chains (`a.b.c...`,
    /// `f()()...`, `a[0][0]...`) are left-deep trees as tall as they are long. Deeper is E0206, not a stack
    /// overflow (binary chains, the long ones in real code, are checked in a loop: checkBinary).
    static constexpr uint32_t kMaxExprDepth = 1024;
    uint32_t exprDepth = 0;
    bool exprDepthReported = false;  // once per outermost expression
    void reportExprDepth(const Expr& at);  // E0206, once per outermost expression
    /// E0206 at `at` when a type grew past TypeContext::kMaxTypeDepth since the last call (the innermost
    /// expression or type expression that made one reports it).
    void reportTypeDepth(const Expr& at);
    uint64_t typeDepthSeen = 0;
    /// Gives the error type to every untyped expression under `root`; a subtree walked before is skipped,
    /// so nested type expressions cost linear time in all.
    void typeSubtree(Expr* root);
    std::unordered_set<const Node*> typedSubtrees;

private:
    AstContext& m_context;
    const SourceManager& m_sources;
    DiagnosticSink& m_diagnostics;
    std::deque<DeclInfo> m_infos;
    std::deque<Scope> m_scopes;
    std::unordered_map<const Decl*, std::vector<ExtensionDecl*>> m_extensions;
    std::vector<ExtensionDecl*> m_allExtensions;
    /// Some interface has a default body or an extension with methods: struct lookups consult interfaces.
    bool m_hasDefaultBodies = false;
    std::unordered_map<const Type*, std::vector<Decl*>> m_defaultMembers;  // addDefaultImplementations' cache
    std::vector<ExtensionDecl*> m_builtinExtensions;  // `extension int`, `extension<let N : int> vector<float, N>`
    std::vector<ExtensionDecl*> m_blanketExtensions;  // `extension<T : IFoo> T`
    std::vector<std::pair<const ExtensionDecl*, const Type*>> m_applying;  // extensionApplies in progress
    std::unordered_map<const Decl*, GenericParamList*> m_paramLists;  // generic parameter -> its list
    std::vector<AggregateDecl*> m_aggregates;
    std::unordered_set<std::string> m_reportedMissing;
    InterfaceDecl* m_coreDecls[kCoreInterfaceCount] = {};
    struct LoadedModule {
        ModuleDecl* module = nullptr;
        Scope* root = nullptr;
        bool checking = false;
    };
    std::unordered_map<const ModuleDecl*, LoadedModule> m_modules;  // by primary file (one per file, however named)
    std::unordered_map<const ModuleDecl*, Scope*> m_moduleRoots;
    std::unordered_map<std::string, ModuleDecl*> m_loadedByName;  // what a plain ModuleLoader returned
    std::unordered_map<const ModuleDecl*, ModuleDecl*> m_primaryOf;  // each file -> its module's primary file
    std::unordered_map<const Scope*, ModuleDecl*> m_moduleOfRoot;    // each module's root scope -> its primary file
    std::unordered_set<const ModuleDecl*> m_legacyModules;           // written without access modifiers
    /// Uses already diagnosed, by (where, what): a call and its callee name resolve to the same declaration.
    std::set<std::pair<uint64_t, const Decl*>> m_accessReported;
    std::unordered_set<const ModuleDecl*> m_unrestricted;  // SemanticChecker::ignoreAccessIn
    bool m_anyAccessControl = false;  // some module checked so far writes an access modifier
    /// The one scope all blocks of a namespace share, by (enclosing scope, name): a reopened block sees what
    /// the earlier ones declared.
    std::map<std::pair<Scope*, std::string_view>, Scope*> m_namespaceScopes;
    bool m_resolvingUsing = false;  // a `using` resolves its path without the usings (no recursion)
    /// The roots a module re-exports to its importers (`__exported import`, transitively), by primary file.
    std::unordered_map<const ModuleDecl*, std::vector<Scope*>> m_exports;
    uint32_t m_importDepth = 0;
    ModuleDecl* m_rayTracingModule = nullptr;  // the implicit ray-tracing import, once loaded (RayTracingModule.h)
    size_t m_rayTracingScanned = 0;             // source files scanned for its names so far
    bool m_rayTracingMentioned = false;         // one of them names something it declares
    static constexpr uint32_t kMaxBaseDepth = 32;  // struct inheritance chains (a cycle is cut here)
    uint32_t m_baseDepth = 0;  // (type, requirement) pairs already diagnosed  // every struct and extension, for the conformance pass
    friend class ScopeGuard;
};

/// Makes `scope` current for its lifetime (lazy resolution of a declaration happens in its own scope).
class ScopeGuard {
public:
    ScopeGuard(Checker& c, Scope* s) : m_c(c), m_saved(c.scope) { c.scope = s; }
    ~ScopeGuard() { m_c.scope = m_saved; }

private:
    Checker& m_c;
    Scope* m_saved;
};

/// The data members of a concrete struct type as the layout stage sees them (FieldQuery.cpp; also
/// SemanticChecker::fieldsOf): the base part first, statics skipped, generic arguments substituted.
std::vector<FieldInfo> dataFieldsOf(Checker& checker, Type* concreteStruct);

}  // namespace facet::compiler::sema
