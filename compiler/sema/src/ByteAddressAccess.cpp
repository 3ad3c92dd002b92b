// Typed byte-address buffer access: `buffer.Load<T>(offset)` and `buffer.Store<T>(offset, value)` (also
// `Store(offset, value)` with a value that is not a uint word, T inferred from it, as Slang's core module
// declares `Store<T>`). The value is read or written word by word at Slang's natural layout; with 32-bit leaves
// only (what this build translates), that layout is the value's words in declaration order, 4 bytes apart.
#include "CheckerImpl.h"

namespace facet::compiler::sema {

namespace {

std::string quoted(std::string_view s) { return "'" + std::string(s) + "'"; }

bool isByteAddress(const Type* t) {
    return t && t->kind == TypeKind::Resource &&
           (t->resource == ResourceKind::ByteAddressBuffer || t->resource == ResourceKind::RWByteAddressBuffer);
}

bool isWordScalar(ScalarKind k) { return k == ScalarKind::Int || k == ScalarKind::UInt || k == ScalarKind::Float; }

}  // namespace

std::string Checker::byteAddressProblem(Type* type, uint32_t depth) {
    if (depth > 32) return "a type nested too deeply";
    switch (type->kind) {
        case TypeKind::Scalar:
        case TypeKind::Vector:
            if (type->hasSymbolicDims()) return "a vector whose size is a generic parameter";
            if (isWordScalar(type->scalar)) return {};
            return "'" + typeName(type) + "' (only 32-bit int, uint and float leaves are translated)";
        case TypeKind::Array:
            if (!type->count.isConst()) return "an array whose size is not a constant";
            return byteAddressProblem(type->element, depth + 1);
        case TypeKind::Struct:
            // The data members as layout sees them: the base part first, statics skipped, arguments substituted.
            for (const FieldInfo& field : dataFieldsOf(*this, type))
                if (std::string p = byteAddressProblem(field.type, depth + 1); !p.empty()) return p;
            return {};
        case TypeKind::Matrix: return "a matrix (its natural layout is not translated yet)";
        case TypeKind::GenericParam:
        case TypeKind::Associated: return "a generic type '" + typeName(type) + "' (its layout is known only once specialized)";
        default: return "'" + typeName(type) + "'";
    }
}

Type* Checker::checkTypedByteAddressAccess(CallExpr* expr, Callee& callee, const std::vector<Type*>& args) {
    if (!isByteAddress(callee.type)) return nullptr;
    const bool load = callee.name == "Load", store = callee.name == "Store";
    if (!load && !store) return nullptr;
    Type* valueType = nullptr;
    if (callee.hasExplicitArgs) {
        if (callee.explicitArgs.size() != 1 || !callee.explicitArgs[0].type) {
            error(DiagCode::NoMatchingOverload, *expr->callee,
                  quoted(std::string(callee.name)) + " of a byte-address buffer takes one type argument");
            return types.errorType();
        }
        valueType = callee.explicitArgs[0].type;
        if (valueType->isError()) return valueType;
    } else if (store && args.size() == 2 && !(args[1]->kind == TypeKind::Scalar && args[1]->scalar == ScalarKind::UInt) &&
               !(args[1]->kind == TypeKind::Scalar && args[1]->scalar == ScalarKind::Int)) {
        valueType = args[1];  // `Store(offset, value)`: Store<T> with T the value's type
    } else {
        return nullptr;  // the word forms
    }
    const std::string what = std::string(callee.name) + "<" + typeName(valueType) + ">";
    if (store && callee.type->resource != ResourceKind::RWByteAddressBuffer) {
        error(DiagCode::NoSuchMember, *expr->callee, "a ByteAddressBuffer is read-only: it has no " + quoted(what));
        return types.errorType();
    }
    const size_t arity = load ? 1 : 2;
    if (args.size() != arity || !convertible(args[0], types.uintType()) ||
        (store && !convertible(args[1], valueType))) {
        error(DiagCode::NoMatchingOverload, *expr,
              "no overload of " + quoted(what) + " takes these arguments: it takes (uint offset" +
                  (store ? ", " + typeName(valueType) + " value)" : ")"));
        return types.errorType();
    }
    if (std::string problem = byteAddressProblem(valueType, 0); !problem.empty()) {
        error(DiagCode::NotAvailableYet, *expr, "byte-address " + what + " of " + problem + " is not supported yet");
        return types.errorType();
    }
    // The lowering reads T from the call's recorded generic arguments.
    std::vector<GenericArg>& recorded = callGenericArgs[expr];
    recorded.assign(1, GenericArg{});
    recorded[0].type = valueType;
    return load ? valueType : types.voidType();
}

}  // namespace facet::compiler::sema
