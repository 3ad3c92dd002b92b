#pragma once
// The core module's interfaces (`IArithmetic`, `IComparable`, `IFloat`, `__BuiltinFloatingPointType` ...): what
// generic math is written against. See CoreInterfaces.cpp for why they are C++ rather than a prelude module.
#include <cstdint>
#include <string_view>

#include "facet/compiler/sema/Type.h"

namespace facet::compiler::sema {

enum class CoreInterface : uint8_t {
    IComparable,
    IArithmetic,
    ILogical,
    IInteger,
    IFloat,
    IRangedValue,
    IDefaultInitializable,
    IDifferentiable,
    BuiltinType,              // __BuiltinType
    BuiltinArithmetic,        // __BuiltinArithmeticType
    BuiltinSignedArithmetic,  // __BuiltinSignedArithmeticType
    BuiltinReal,              // __BuiltinRealType
    BuiltinInteger,           // __BuiltinIntegerType
    BuiltinFloatingPoint,     // __BuiltinFloatingPointType
    BuiltinLogical,           // __BuiltinLogicalType
    Count
};
constexpr uint32_t kCoreInterfaceCount = uint32_t(CoreInterface::Count);

/// A set of core interfaces, one bit each.
using CoreSet = uint32_t;
constexpr CoreSet coreBit(CoreInterface c) { return CoreSet(1) << uint32_t(c); }

/// The core interface spelled `name`; false when there is none.
bool coreInterfaceNamed(std::string_view name, CoreInterface& out);
std::string_view coreInterfaceName(CoreInterface c);
/// The interfaces `c` inherits directly.
CoreSet coreInterfaceBases(CoreInterface c);
/// The core interfaces a builtin scalar or vector type conforms to (inherited ones included); 0 for others.
CoreSet builtinTypeConformances(const ast::Type* type);
/// True for the core interfaces a user type may declare conformance to today: those whose requirements the
/// checker can check for it (IDefaultInitializable, IDifferentiable). The others stand for the builtin
/// operators of the scalars and vectors; a struct claiming them is diagnosed (E0350).
bool userConformable(CoreInterface c);

}  // namespace facet::compiler::sema
