#pragma once
// The checker's types. Every type is made by a TypeContext, which keeps one object per distinct type
// (hash-consing), so two types are equal exactly when their pointers are equal. Types never change after
// they are made. The AST's `Expr::type` slots point at these objects.
#include <cstdint>
#include <deque>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "facet/compiler/ast/Decl.h"

namespace facet::compiler::ast {

enum class TypeKind : uint8_t {
    Error,         // the type of something already diagnosed: converts to and from anything, silently
    Void,
    Scalar,        // bool, int, uint, half, float, double ...
    Vector,        // vector<T, N>; N is a constant or a generic value parameter
    Matrix,        // matrix<T, R, C>
    Array,         // T[N], T[] (unsized)
    Struct,        // a StructDecl, with its generic arguments
    Interface,     // an InterfaceDecl (as a bound or as the type of an existential value)
    Enum,
    GenericParam,  // a GenericTypeParamDecl seen from inside its generic: only its bounds are known
    Associated,    // `M.Pattern`: an associated type of a type that is only known through its bounds
    This,          // `This` inside an interface: the conforming type
    Resource,      // Texture2D<T>, SamplerState, StructuredBuffer<T>, ParameterBlock<T> ... (opaque builtins)
    Namespace,     // what a namespace name denotes in an expression (`ns.f`, `ns::T`)
    Overloads,     // a name denoting functions; the call resolves which
    TypeOf,        // the type of an expression that denotes a type (`float3` in `float3(1, 2, 3)`)
};

/// In widening order (implicit conversions and the common type of mixed operands follow it).
enum class ScalarKind : uint8_t { Bool, Int8, UInt8, Int16, UInt16, Int, UInt, Int64, UInt64, Half, Float, Double };
constexpr unsigned kScalarKindCount = 12;
const char* scalarName(ScalarKind kind);
inline bool isFloatScalar(ScalarKind k) { return k == ScalarKind::Half || k == ScalarKind::Float || k == ScalarKind::Double; }
inline bool isIntegerScalar(ScalarKind k) { return k != ScalarKind::Bool && !isFloatScalar(k); }

/// The builtin opaque types; the table in Builtins.cpp says their names, element types and methods.
/// Ranges matter: Texture1D..TextureCubeArray are the sampled textures, RWTexture1D..RWTexture3D the storage
/// images, Sampler1D..SamplerCubeArray the combined texture-samplers (each the texture of the same shape with
/// its sampler: see combinedTextureKind).
enum class ResourceKind : uint8_t {
    Texture1D, Texture1DArray, Texture2D, Texture2DArray, Texture3D, TextureCube, TextureCubeArray,
    RWTexture1D, RWTexture1DArray, RWTexture2D, RWTexture2DArray, RWTexture3D,
    SamplerState, SamplerComparisonState,
    StructuredBuffer, RWStructuredBuffer, ByteAddressBuffer, RWByteAddressBuffer, Buffer, RWBuffer,
    ConstantBuffer, ParameterBlock,
    String,  // `string`: the type of string literals (Slang has it; no operations beyond copies)
    Sampler1D, Sampler1DArray, Sampler2D, Sampler2DArray, Sampler3D, SamplerCube, SamplerCubeArray,
    RaytracingAccelerationStructure,  // known to the checker; no target here has ray tracing
    /// `Optional<T>`: what `v as T` gives (`hasValue`, `value`); `none` is Optional<void>. A value type, given
    /// its representation by lowering (LowerExistentials.cpp); never a shader parameter.
    Optional,
};

struct IntExpr;


/// `unorm` / `snorm` on a texture or typed buffer element (`RWTexture2D<unorm float4>`): its texels are stored
/// as normalized 8-bit integers, read as floats in [0, 1] / [-1, 1]. Kept in a resource type's `rows`.
enum class TexelNorm : uint32_t { None = 0, Unorm = 1, Snorm = 2 };
inline TexelNorm texelNormOf(const class Type* resource);

/// Sampler2D, SamplerCube, ...: a texture and its sampler in one binding (GLSL sampler2D).
inline bool isCombinedSampler(ResourceKind k) { return k >= ResourceKind::Sampler1D && k <= ResourceKind::SamplerCubeArray; }
/// The texture kind of the same shape as a combined texture-sampler (Sampler2D: Texture2D); other kinds as they are.
inline ResourceKind combinedTextureKind(ResourceKind k) {
    if (!isCombinedSampler(k)) return k;
    return ResourceKind(uint8_t(ResourceKind::Texture1D) + (uint8_t(k) - uint8_t(ResourceKind::Sampler1D)));
}

/// A compile-time integer: a vector size, an array size, a generic value argument. It is a constant, or a
/// generic value parameter (`let N : int`) whose value is only known at specialization, or an affine function
/// of one (`N * 2`, `N + 1`, `2 * N - 1`): scale * N + value, or any other integer expression of them
/// (`N * M`, `N / 2 + 1`, `N << 1`, `N > 4 ? 2 : 1`): an IntExpr, interned by the TypeContext.
struct IntVal {
    enum class Kind : uint8_t { None, Const, Param, Expr };
    Kind kind = Kind::None;
    int64_t value = 0;  // Const: the value; Param: the offset added to scale * param
    const GenericValueParamDecl* param = nullptr;
    int64_t scale = 1;  // Param only
    const IntExpr* expr = nullptr;  // Expr only (one object per distinct expression: compared by address)

    static IntVal constant(int64_t v) { return {Kind::Const, v, nullptr, 1}; }
    static IntVal ofParam(const GenericValueParamDecl* p) { return {Kind::Param, 0, p, 1}; }
    bool isConst() const { return kind == Kind::Const; }
    /// Known only at specialization: a parameter, an affine function of one, or an expression of several.
    bool isSymbolic() const { return kind == Kind::Param || kind == Kind::Expr; }
    /// The parameter itself (`N`), not a function of it.
    bool isPlainParam() const { return kind == Kind::Param && scale == 1 && value == 0; }
    /// This value once its parameter is known to be `arg` (a constant, or another parameter's affine value).
    IntVal applied(const IntVal& arg) const {
        if (kind != Kind::Param || arg.kind == Kind::None) return *this;
        if (arg.kind == Kind::Const) return constant(int64_t(uint64_t(scale) * uint64_t(arg.value) + uint64_t(value)));
        return {Kind::Param, int64_t(uint64_t(scale) * uint64_t(arg.value) + uint64_t(value)), arg.param,
                int64_t(uint64_t(scale) * uint64_t(arg.scale))};
    }
    bool operator==(const IntVal& o) const {
        return kind == o.kind && value == o.value && param == o.param && scale == o.scale && expr == o.expr;
    }
};

/// An integer expression of generic value parameters that is not affine in one of them; its operands are
/// IntVals (b and c unused by the unary operators; c is the else value of Select, a the condition).
struct IntExpr {
    enum class Op : uint8_t {
        Add, Sub, Mul, Div, Mod, Shl, Shr, BitAnd, BitOr, BitXor,
        Less, LessEqual, Greater, GreaterEqual, Equal, NotEqual, LogicalAnd, LogicalOr,
        Neg, BitNot, Not, Select,
    };
    Op op = Op::Add;
    IntVal a, b, c;
};

/// One argument of a generic application: a type, or a value.
struct GenericArg {
    Type* type = nullptr;
    IntVal value;
    bool operator==(const GenericArg& o) const { return type == o.type && value == o.value; }
};

class Type {
public:
    TypeKind kind = TypeKind::Error;
    ScalarKind scalar = ScalarKind::Float;  // Scalar; the element of Vector and Matrix
    ResourceKind resource = ResourceKind::Texture2D;
    uint32_t rows = 0;       // Matrix rows; Resource: the element's TexelNorm (RWTexture2D<unorm float4>)
    uint32_t cols = 0;       // Vector size, Matrix columns
    IntVal count;            // Array size (None when unsized)
    /// Vector/Matrix dimensions given by a generic value parameter (`vector<float, N>`): Param here, and
    /// rows/cols 0; None when the dimension is the constant in rows/cols.
    IntVal symRows, symCols;
    Type* element = nullptr; // Vector/Matrix: the scalar type; Array: element; Resource: T; TypeOf: the type
    Type* base = nullptr;    // Associated: the type it belongs to
    Decl* decl = nullptr;    // Struct, Interface, Enum, GenericParam, Associated, This (its interface), Namespace
    std::vector<GenericArg> args;  // Struct: its generic arguments, in the order of its parameters
    /// 1 + the deepest of element, base and the type arguments (set by TypeContext; at most kMaxTypeDepth).
    uint32_t depth = 1;

    bool isError() const { return kind == TypeKind::Error; }
    bool isNumericShape() const { return kind == TypeKind::Scalar || kind == TypeKind::Vector || kind == TypeKind::Matrix; }
    /// A vector or matrix with a dimension only known at specialization.
    bool hasSymbolicDims() const { return symRows.isSymbolic() || symCols.isSymbolic(); }
    /// Same vector/matrix shape (kind and dimensions, symbolic ones included), whatever the element.
    bool sameShape(const Type* o) const {
        return kind == o->kind && rows == o->rows && cols == o->cols && symRows == o->symRows && symCols == o->symCols;
    }
    /// Scalar, vector or matrix: the scalar kind of its elements.
    ScalarKind elementScalar() const { return scalar; }
};

inline TexelNorm texelNormOf(const Type* resource) {
    return resource && resource->kind == TypeKind::Resource ? TexelNorm(resource->rows) : TexelNorm::None;
}

/// The scalar an enum type is stored and computed as: its underlying type (int when none is written).
inline ScalarKind enumScalar(const Type* t) {
    const auto* e = t && t->kind == TypeKind::Enum && t->decl ? static_cast<const EnumDecl*>(t->decl) : nullptr;
    return e && e->underlying ? e->underlying->scalar : ScalarKind::Int;
}

/// Maps the parameters of a generic (and `This`) to what they stand for, for member types of an applied
/// generic (`LightArray<PointLight, 4>.lights`) and interface requirements seen from a conforming type.
struct Substitution {
    std::vector<std::pair<const Decl*, GenericArg>> map;
    Type* thisType = nullptr;
    const GenericArg* find(const Decl* param) const {
        for (const auto& entry : map)
            if (entry.first == param) return &entry.second;
        return nullptr;
    }
    bool empty() const { return map.empty() && thisType == nullptr; }
};

/// The owner of every type of a compilation. Types are deduplicated: asking twice for float3 gives the same
/// object, so checking compares pointers.
class TypeContext {
public:
    TypeContext();
    TypeContext(const TypeContext&) = delete;
    TypeContext& operator=(const TypeContext&) = delete;

    Type* errorType() { return m_error; }
    Type* voidType() { return m_void; }
    Type* scalar(ScalarKind kind) { return m_scalars[unsigned(kind)]; }
    Type* boolType() { return scalar(ScalarKind::Bool); }
    Type* intType() { return scalar(ScalarKind::Int); }
    Type* uintType() { return scalar(ScalarKind::UInt); }
    Type* floatType() { return scalar(ScalarKind::Float); }
    Type* vector(ScalarKind element, uint32_t size);
    Type* matrix(ScalarKind element, uint32_t rows, uint32_t cols);
    /// `vector<T, N>` / `matrix<T, R, C>` whose dimensions are constants or generic value parameters; a
    /// constant dimension gives the ordinary vector or matrix type.
    Type* vectorOf(ScalarKind element, IntVal size);
    Type* matrixOf(ScalarKind element, IntVal rows, IntVal cols);
    Type* array(Type* element, IntVal count);
    Type* declType(TypeKind kind, Decl* decl, std::vector<GenericArg> args = {});
    Type* genericParam(GenericTypeParamDecl* decl) { return declType(TypeKind::GenericParam, decl); }
    Type* associated(Type* base, AssociatedTypeDecl* decl);
    Type* thisType(InterfaceDecl* decl) { return declType(TypeKind::This, decl); }
    Type* resource(ResourceKind kind, Type* element, TexelNorm norm = TexelNorm::None);
    Type* typeOf(Type* type);
    Type* overloads() { return m_overloads; }
    Type* namespaceType(Decl* decl) { return declType(TypeKind::Namespace, decl); }
    /// A scalar, vector or matrix with `shape`'s shape and `element`'s scalar kind.
    Type* withElement(Type* shape, ScalarKind element);

    /// `op` applied to compile-time integers: folded when they are constants, kept affine in one parameter
    /// where it is (`N * 2 + 1`), an interned IntExpr otherwise. False when it has no value (a constant
    /// division by zero).
    bool intOp(IntExpr::Op op, const IntVal& a, const IntVal& b, const IntVal& c, IntVal& out);
    /// `v` with its generic value parameters replaced as `subst` says (and folded).
    IntVal substituteInt(const IntVal& v, const Substitution& subst);

    /// `type` with generic parameters and `This` replaced as `subst` says. Associated types of a base that
    /// becomes concrete stay Associated here; the checker resolves them (it knows the member types).
    Type* substitute(Type* type, const Substitution& subst);

    size_t typeCount() const { return m_types.size(); }

    /// How deep a type may nest (`A<A<A<...>>>`, arrays of arrays, through typedef chains or generic
    /// recursion): a type deeper than this is the error type instead, so no type costs unbounded recursion
    /// (names, substitution, normalisation) and chains of typedefs cost linear time. tooDeepCount() counts
    /// those refusals, for the checker to diagnose (E0206) where one happened.
    static constexpr uint32_t kMaxTypeDepth = 256;
    uint64_t tooDeepCount() const { return m_tooDeep; }

private:
    Type* intern(const Type& proto);

    /// What one substitution has done so far, by type: a few entries inline (most types are small), a map
    /// beyond (the shared subtrees of a large type).
    class SubstitutionMemo {
    public:
        Type* find(Type* type) const;
        void add(Type* type, Type* result);

    private:
        static constexpr size_t kInline = 16;
        std::pair<Type*, Type*> m_inline[kInline];
        size_t m_count = 0;
        std::unordered_map<Type*, Type*> m_overflow;
    };
    Type* substituteShared(Type* type, const Substitution& subst, SubstitutionMemo& done);

    std::deque<Type> m_types;
    std::deque<IntExpr> m_intExprs;
    struct IntExprHash {
        size_t operator()(const IntExpr* e) const;
    };
    struct IntExprEqual {
        bool operator()(const IntExpr* a, const IntExpr* b) const {
            return a->op == b->op && a->a == b->a && a->b == b->b && a->c == b->c;
        }
    };
    std::unordered_set<const IntExpr*, IntExprHash, IntExprEqual> m_intExprSet;
    struct IdentityHash {
        size_t operator()(const Type* t) const;
    };
    struct IdentityEqual {
        bool operator()(const Type* a, const Type* b) const;
    };
    std::unordered_set<const Type*, IdentityHash, IdentityEqual> m_interned;
    Type* m_error = nullptr;
    Type* m_void = nullptr;
    Type* m_overloads = nullptr;
    Type* m_scalars[kScalarKindCount] = {};
    // float3, float4x4 ...: asked for all the time; kept at hand instead of building and hashing a key.
    Type* m_vectors[kScalarKindCount][5] = {};
    Type* m_matrices[kScalarKindCount][5][5] = {};
    uint64_t m_tooDeep = 0;
};

/// How a type is written in messages: `float3`, `vector<half,2>`, `LightArray<PointLight,4>`, `M.Pattern`.
std::string typeName(const Type* type);
/// The scalar, vector or matrix type's dimensions as one count (1 for a scalar).
uint32_t elementCount(const Type* type);

}  // namespace facet::compiler::ast
