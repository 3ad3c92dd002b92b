// The core module's interfaces, in C++.
//
// Why C++ and not a prelude written in the language: in Slang's core module these interfaces are declared
// with requirements (`add`, `lessThan`, `__init(int)`) that the builtin types satisfy with intrinsic
// operations, and the operators on a `T : IArithmetic` are generic functions that call the requirements.
// Facet's builtin scalars, vectors and their operators are already the checker's C++ tables (BuiltinTypes.cpp,
// Intrinsics.cpp, CheckOperators.cpp), and specialization clones a generic function with its type arguments
// substituted (passes/Specialize.cpp), so an operator applied to `T` in generic code becomes the operator on
// `int` or `float3` itself: no witness tables, no method calls to inline, and the GLSL is what the concrete
// code would give. A prelude module would have to be parsed and checked for every compilation (the front-end
// benchmark), would need builtin-type extensions and an intrinsic-operator mechanism only to express what
// these tables already say, and would still need this C++ to tie the requirements to the operators. So the
// interfaces are InterfaceDecls the checker makes on first use (CoreDecls in the checker), their inheritance
// and the builtin types' conformances are the tables below, and what a bound lets generic code do (operators,
// `T(x)`, intrinsics, `T.maxValue`) is decided from the set of core interfaces in the bound's closure
// (GenericMath.cpp).
#include "CoreInterfaces.h"

namespace facet::compiler::sema {

using ast::ScalarKind;
using ast::TypeKind;
using C = CoreInterface;

namespace {

struct CoreEntry {
    std::string_view name;
    CoreSet bases;
};

// In CoreInterface order.
constexpr CoreEntry kCore[kCoreInterfaceCount] = {
    {"IComparable", 0},
    {"IArithmetic", coreBit(C::IComparable)},
    {"ILogical", coreBit(C::IComparable)},
    {"IInteger", coreBit(C::IArithmetic) | coreBit(C::ILogical)},
    {"IFloat", coreBit(C::IArithmetic) | coreBit(C::IDifferentiable)},
    {"IRangedValue", 0},
    {"IDefaultInitializable", 0},
    {"IDifferentiable", 0},
    {"__BuiltinType", coreBit(C::IDefaultInitializable)},
    {"__BuiltinArithmeticType", coreBit(C::BuiltinType) | coreBit(C::IArithmetic)},
    {"__BuiltinSignedArithmeticType", coreBit(C::BuiltinArithmetic)},
    {"__BuiltinRealType", coreBit(C::BuiltinSignedArithmetic)},
    {"__BuiltinIntegerType", coreBit(C::BuiltinArithmetic) | coreBit(C::IInteger)},
    {"__BuiltinFloatingPointType", coreBit(C::BuiltinReal) | coreBit(C::IFloat)},
    {"__BuiltinLogicalType", coreBit(C::BuiltinType) | coreBit(C::ILogical)},
};

CoreSet closure(CoreSet direct) {
    CoreSet all = direct, before = 0;
    while (all != before) {
        before = all;
        for (uint32_t i = 0; i < kCoreInterfaceCount; ++i)
            if (all & (CoreSet(1) << i)) all |= kCore[i].bases;
    }
    return all;
}

bool isSignedScalar(ScalarKind k) {
    return k == ScalarKind::Int8 || k == ScalarKind::Int16 || k == ScalarKind::Int || k == ScalarKind::Int64 ||
           ast::isFloatScalar(k);
}

}  // namespace

bool coreInterfaceNamed(std::string_view name, CoreInterface& out) {
    // Every core name starts with 'I' or '_': most names are rejected by their first character.
    if (name.empty() || (name[0] != 'I' && name[0] != '_')) return false;
    for (uint32_t i = 0; i < kCoreInterfaceCount; ++i)
        if (kCore[i].name == name) {
            out = CoreInterface(i);
            return true;
        }
    return false;
}

std::string_view coreInterfaceName(CoreInterface c) { return kCore[uint32_t(c)].name; }

CoreSet coreInterfaceBases(CoreInterface c) { return kCore[uint32_t(c)].bases; }

CoreSet builtinTypeConformances(const ast::Type* type) {
    if (type->kind == TypeKind::Matrix) {
        // As Slang's `extension matrix<T, R, C> : IFloat` for floating-point elements: arithmetic
        // elementwise (`*` is componentwise, as HLSL's), so `add<T : IArithmetic>` takes a float3x3. Integer
        // matrices have the same elementwise arithmetic; bool matrices only their default value.
        if (type->hasSymbolicDims()) return 0;
        CoreSet direct = coreBit(C::IDefaultInitializable);
        if (ast::isFloatScalar(type->scalar)) direct |= coreBit(C::IFloat);
        else if (type->scalar != ScalarKind::Bool) direct |= coreBit(C::IArithmetic);
        return closure(direct);
    }
    if (type->kind != TypeKind::Scalar && type->kind != TypeKind::Vector) return 0;
    const ScalarKind k = type->scalar;
    if (type->kind == TypeKind::Scalar) {
        // As Slang's core module: every scalar is a __BuiltinType; the numbers have ranges.
        if (k == ScalarKind::Bool) return closure(coreBit(C::BuiltinLogical));
        CoreSet direct = coreBit(C::IRangedValue);
        // Integers are also __BuiltinLogicalType (their bit operators).
        direct |= ast::isFloatScalar(k) ? coreBit(C::BuiltinFloatingPoint)
                                        : coreBit(C::BuiltinInteger) | coreBit(C::BuiltinLogical);
        if (isSignedScalar(k)) direct |= coreBit(C::BuiltinSignedArithmetic);
        return closure(direct);
    }
    // Vectors: arithmetic elementwise (float vectors are IFloat, integer vectors IInteger, bool vectors
    // ILogical), but none of the __Builtin*Type interfaces, which Slang keeps for scalars.
    if (type->hasSymbolicDims()) return 0;
    CoreSet direct = coreBit(C::IDefaultInitializable);
    if (k == ScalarKind::Bool) direct |= coreBit(C::ILogical);
    else direct |= ast::isFloatScalar(k) ? coreBit(C::IFloat) : coreBit(C::IInteger);
    return closure(direct);
}

bool userConformable(CoreInterface c) { return c == C::IDefaultInitializable || c == C::IDifferentiable; }

}  // namespace facet::compiler::sema
