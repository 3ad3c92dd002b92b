#pragma once
// The requirement methods of the core interfaces (Slang's core module: IComparable's `equals`, IArithmetic's
// `add`, ILogical's `shl`, IInteger's `toInt`, IFloat's `toFloat` ...) called on a builtin scalar, vector or
// matrix, or on a type parameter bounded by those interfaces. The checker records which one a call is; the
// lowering emits the builtin operation it stands for.
#include <cstdint>

namespace facet::compiler::sema {

enum class CoreMethod : uint8_t {
    None,
    // IComparable: one bool. On a vector or matrix Slang compares the first elements (`lessThan`) or all of
    // them (`equals`).
    Equals, LessThan, LessThanOrEquals,
    // IArithmetic.
    Add, Sub, Mul, Div, Mod, Neg,
    // ILogical: `and`, `or` and `not` are logical (through bool), the others bitwise.
    Shl, Shr, BitAnd, BitOr, BitXor, BitNot, And, Or, Not,
    // IInteger and IFloat: the (first element's) value as a scalar; `scale` multiplies by a float scalar.
    ToInt, ToInt64, ToUInt, ToUInt64, ToFloat, Scale,
};

}  // namespace facet::compiler::sema
