#pragma once
// Facet's IR: a typed, structured representation of a checked module, between the AST and the targets.
//
// It is structured (statements keep `if`, loops and `switch`, expressions are trees), in the style of naga's
// IR: GLSL is a structured language, so keeping the structure makes the emitters small and the output
// readable, and nothing a shading language needs is lost. What the IR adds over the checked AST:
//   - every name is resolved to an IR entity (parameter, local, global, field index, function, witness);
//   - every implicit conversion is explicit (Convert, Splat), so every operand has the type its operator needs;
//   - member functions are free functions with an explicit `this` parameter (inout when [mutating]);
//   - intrinsic and resource-method calls name the operation, with converted operands;
//   - calls through an interface bound are WitnessCall nodes that name the requirement and the type the
//     call is made on, so that generic code stays symbolic until the specialization pass resolves them
//     through the module's witness tables.
// Types are the checker's hash-consed ast::Type objects (pointer equality is type equality).
#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "facet/common/ShaderStage.h"
#include "facet/compiler/SourceManager.h"
#include "facet/compiler/ast/Decl.h"
#include "facet/compiler/sema/Type.h"

namespace facet::compiler::ir {

using ast::GenericArg;
using ast::IntVal;
using ast::Type;

struct Function;
struct Global;
struct Local;

enum class ExprOp : uint8_t {
    // Leaves.
    ConstInt,      // intValue, of an integer or bool scalar type
    ConstFloat,    // floatValue
    ParamRef,      // index: the function's parameter
    LocalRef,      // local
    GlobalRef,     // global
    GenericValue,  // decl: a generic value parameter (`let N : int`), folded by specialization
    // Access paths (l-values when their root is a parameter, local or writable global).
    Field,         // operands[0].field `index` of its struct type (name kept for printing)
    Index,         // operands[0][operands[1]]: arrays, vectors, matrices (a row), buffers, RW textures
    Swizzle,       // operands[0].xyzw: `swizzle` holds up to 4 component indices, `index` their count
    Deref,         // the contents of a ParameterBlock<T> / ConstantBuffer<T> (type T)
    // Computation.
    Unary,         // unaryOp operands[0]
    Binary,        // operands[0] binaryOp operands[1] (&& and || short-circuit)
    Select,        // operands[0] ? operands[1] : operands[2]
    Convert,       // operands[0] to this node's type (same shape, other element type; or a struct copy)
    Splat,         // scalar operands[0] to this vector/matrix type (already of its element type)
    Construct,     // a vector, matrix, struct or array from operands (flattened for vectors and matrices)
    Call,          // callee(operands) with genericArgs for a generic callee
    WitnessCall,   // requirement `decl` of interface `iface`, for type `subject`, with operands (this first for
                   // instance requirements); genericArgs for a generic requirement
    Intrinsic,     // `name`(operands): dot, mul, InterlockedAdd, barriers ...
    ResourceCall,  // operands[0].`name`(operands[1..]): Sample, Load, GetDimensions, byte-address loads ...
    Assign,        // operands[0] = / += ... operands[1] (assignOp); its value is the stored value
    IncDec,        // ++/-- (unaryOp: Pre/PostIncrement/Decrement) of the l-value operands[0]
    Comma,         // operands[0], operands[1]
};
const char* exprOpName(ExprOp op);

/// Binary comparisons written through a core requirement method on a generic `T : IComparable`
/// (`a.lessThan(b)`, `a.equals(b)`) carry in `index` how Slang defines them once T is a vector: by the first
/// elements, or by all of them; specialization rewrites them so (the operators themselves carry 0).
constexpr uint32_t kCompareFirstElements = 1;
constexpr uint32_t kCompareAllElements = 2;
/// A Construct typed a type parameter, without operands, with this `index`: the default of that type (`T t;`,
/// `T()` with T : IDefaultInitializable), made concrete by specialization (Module::defaultInitOf).
constexpr uint32_t kDefaultOfTypeParameter = 1;

/// One IR expression. Payload fields are used as the op says; unused ones stay at their defaults.
struct Expr {
    ExprOp op = ExprOp::ConstInt;
    Type* type = nullptr;
    SourceLoc loc;
    int64_t intValue = 0;
    double floatValue = 0;
    uint32_t index = 0;
    uint8_t swizzle[4] = {};
    ast::UnaryOp unaryOp = ast::UnaryOp::Plus;
    ast::BinaryOp binaryOp = ast::BinaryOp::Add;
    ast::AssignOp assignOp = ast::AssignOp::Assign;
    Local* local = nullptr;
    Global* global = nullptr;
    Function* callee = nullptr;
    const ast::Decl* decl = nullptr;          // GenericValue parameter, WitnessCall requirement
    const ast::InterfaceDecl* iface = nullptr; // WitnessCall
    Type* subject = nullptr;                  // WitnessCall: the type the requirement is looked up on
    /// WitnessCall of a generic interface's requirement: the interface's arguments (`IConvert<float>`), so a
    /// type conforming to IConvert<int> and IConvert<float> is asked for the right one.
    std::vector<GenericArg> ifaceArgs;
    std::string_view name;                    // Field, Intrinsic, ResourceCall (static or AST-owned text)
    std::vector<GenericArg> genericArgs;
    std::vector<Expr*> operands;
};

enum class StmtOp : uint8_t {
    Block,     // children
    Eval,      // expr, for its effects
    Var,       // local, optional init (expr)
    If,        // expr ? body : elseBody (elseBody may be null)
    For,       // init (a statement, may be null), expr condition (may be null), step (may be null), body
    While,     // expr, body
    DoWhile,   // body, expr
    Switch,    // expr, children: Case statements, each followed by the statements of that case
    Case,      // caseValue, or the default label when isDefault
    Break,
    Continue,
    Return,    // expr (null in a void function)
    Discard,
};
const char* stmtOpName(StmtOp op);

enum class LoopHint : uint8_t { None, Unroll, Loop };

struct Stmt {
    StmtOp op = StmtOp::Block;
    SourceLoc loc;
    Expr* expr = nullptr;
    Local* local = nullptr;
    Stmt* init = nullptr;
    Expr* step = nullptr;
    Stmt* body = nullptr;
    Stmt* elseBody = nullptr;
    std::vector<Stmt*> children;
    int64_t caseValue = 0;
    bool isDefault = false;
    LoopHint loopHint = LoopHint::None;
};

enum class ParamDirection : uint8_t { In, Out, InOut };

/// `: SV_Position`, `: TEXCOORD0` (empty when none).
struct Semantic {
    std::string name;  // as written, case kept
    bool empty() const { return name.empty(); }
};

/// Interpolation and other qualifiers of varyings that matter to the targets.
enum class Interpolation : uint8_t { Default, Flat, NoPerspective, Centroid, Sample };

struct Param {
    std::string name;
    Type* type = nullptr;
    ParamDirection direction = ParamDirection::In;
    Semantic semantic;
    Interpolation interpolation = Interpolation::Default;
    bool isThis = false;    // the explicit `this` of a lowered member function
    bool isUniform = false; // an entry-point `uniform` parameter (ParameterBlock<T>, resources, uniform data)
    const ast::Decl* decl = nullptr;
};

struct Local {
    std::string name;
    Type* type = nullptr;
    uint32_t id = 0;  // unique in its function (locals of different scopes may share a name)
    const ast::Decl* decl = nullptr;
};

/// A generic parameter of a function or struct, with its interface bounds.
struct GenericParam {
    const ast::Decl* decl = nullptr;  // GenericTypeParamDecl or GenericValueParamDecl
    bool isValue = false;
    std::vector<const ast::InterfaceDecl*> bounds;
};

/// The project's one stage enumeration (facet/common/ShaderStage.h).
using Stage = ShaderStage;

struct Function {
    std::string name;      // the source name (`eval`); member functions: the struct's too, in `qualifiedName`
    std::string qualifiedName;  // `Lambertian.eval`, unique in the module with its decl
    const ast::CallableDecl* decl = nullptr;
    const ast::Decl* owner = nullptr;  // the struct or extension of a member function
    std::vector<GenericParam> generics;  // the owner's, then the function's own
    std::vector<Param> params;
    Type* result = nullptr;
    Semantic resultSemantic;
    Stmt* body = nullptr;  // null for a function without a body (a requirement is never lowered)
    std::vector<Local*> locals;
    bool isStatic = true;      // false for instance member functions (params[0] is `this`)
    bool isMutating = false;
    std::optional<Stage> stage;  // entry points ([shader("...")] or [numthreads]); empty otherwise
    uint32_t numThreads[3] = {1, 1, 1};
};

enum class GlobalKind : uint8_t {
    Uniform,        // a loose global uniform value or resource (including `uniform` written or implied)
    CBufferMember,  // a member of a `cbuffer` (see group)
    StaticConst,    // `static const`: a compile-time constant with init
    Static,         // `static` mutable per-invocation global
    Groupshared,    // `groupshared`
};
const char* globalKindName(GlobalKind kind);

struct UniformGroup;

struct Global {
    std::string name;
    Type* type = nullptr;
    GlobalKind kind = GlobalKind::Uniform;
    Expr* init = nullptr;
    UniformGroup* group = nullptr;  // CBufferMember
    const ast::VarDecl* decl = nullptr;
    bool rowMajor = false, columnMajor = false;  // written layout modifiers
};

/// A `cbuffer Name { ... }`: its members, in order, laid out together as one uniform buffer.
struct UniformGroup {
    std::string name;
    std::vector<Global*> members;
    const ast::CBufferDecl* decl = nullptr;
};

struct Field {
    std::string name;
    Type* type = nullptr;  // in terms of the struct's generic parameters
    Semantic semantic;
    Interpolation interpolation = Interpolation::Default;
    bool rowMajor = false, columnMajor = false;
    const ast::VarDecl* decl = nullptr;
    /// The base part of a struct that inherits from a struct (`struct D : B`): its first field, of type B.
    bool isBase = false;
};

/// A struct declaration with its fields. A generic struct has one definition; its applications
/// (`LightArray<PointLight, 4>`) are ast::Types with arguments, instantiated by specialization.
struct StructDef {
    std::string name;
    const ast::StructDecl* decl = nullptr;
    /// A specialized module's instance of the struct: its concrete type (`LightArray<PointLight,4>`); null
    /// in a generic module, where `generics` lists the parameters the field types refer to.
    Type* type = nullptr;
    std::vector<GenericParam> generics;
    std::vector<Field> fields;
};

/// What a requirement is satisfied with in one conformance.
struct Witness {
    Function* function = nullptr;  // method and constructor requirements (a default body: the interface's)
    Type* type = nullptr;          // associated types (in terms of the conformer's generic parameters)
    const Global* value = nullptr; // `static const` requirements: the conformer's constant
    /// The leading generic arguments `function` takes (its owner's parameters: the struct's, an extension's,
    /// or `This` for an interface's default body), in terms of the table's parameters.
    std::vector<GenericArg> args;
};

/// How a type conforms to an interface: one entry per requirement of the interface (requirements of
/// inherited interfaces are in those interfaces' tables), keyed by the requirement decl. The conformer is a
/// struct (its declared conformances) or an extension (what it adds); `pattern` is the type it applies to, in
/// terms of the struct's or the extension's generic parameters (`Box<T>`, `int`, `vector<float, N>`, `T` for a
/// blanket extension), and `ifaceArgs` the interface's arguments in the same terms.
struct WitnessTable {
    const ast::Decl* conformer = nullptr;
    const ast::InterfaceDecl* iface = nullptr;
    Type* pattern = nullptr;
    std::vector<GenericArg> ifaceArgs;
    std::map<const ast::Decl*, Witness> entries;
};

/// A lowered module (or a specialized kernel): owns every node. Functions, structs and globals are kept in
/// the order of their declarations, so printed IR and emitted code follow the source.
class Module {
public:
    Module() = default;
    Module(const Module&) = delete;
    Module& operator=(const Module&) = delete;

    Expr* newExpr(ExprOp op, Type* type, SourceLoc loc);
    Stmt* newStmt(StmtOp op, SourceLoc loc);
    Local* newLocal(Function& function, std::string name, Type* type, const ast::Decl* decl);
    Function* newFunction();
    Global* newGlobal();
    UniformGroup* newGroup();
    StructDef* newStruct();
    WitnessTable* newWitnessTable();

    std::vector<Function*> functions;
    std::vector<Global*> globals;
    std::vector<UniformGroup*> groups;
    std::vector<StructDef*> structs;
    std::vector<WitnessTable*> witnessTables;

    /// Lookups from the declarations the checker resolved names to.
    std::map<const ast::Decl*, Function*> functionOf;
    std::map<const ast::Decl*, Global*> globalOf;
    std::map<const ast::Decl*, StructDef*> structOf;
    /// Each struct's default value as a function (`S_default()`, generic over the struct's parameters), made
    /// when generic code asks for the default of a type parameter: a Construct typed T without operands
    /// (`T t;`, `T()` with T : IDefaultInitializable), which specialization replaces with a call of it (or a
    /// zero, for a builtin type).
    std::map<const ast::Decl*, Function*> defaultInitOf;
    /// A specialized module: the instance of each concrete struct type (structs lists them so that every
    /// struct comes after the structs its fields use).
    std::map<const Type*, StructDef*> instanceOf;

    /// The table for (conformer, iface, ifaceArgs); null when there is none.
    const WitnessTable* findWitnessTable(const ast::Decl* conformer, const ast::InterfaceDecl* iface,
                                         const std::vector<GenericArg>& ifaceArgs = {}) const;
    /// The function named `name` (its source name or qualified name); null when none or several.
    Function* findFunction(std::string_view name) const;

private:
    std::deque<Expr> m_exprs;
    std::deque<Stmt> m_stmts;
    std::deque<Local> m_locals;
    std::deque<Function> m_functions;
    std::deque<Global> m_globals;
    std::deque<UniformGroup> m_groups;
    std::deque<StructDef> m_structs;
    std::deque<WitnessTable> m_tables;
};

}  // namespace facet::compiler::ir
