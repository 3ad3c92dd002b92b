// Generic math: what a type parameter bounded by the core interfaces (CoreInterfaces.cpp) may do. `T : IArithmetic`
// has + - * / % and unary -, `T : IComparable` the comparisons, `T : ILogical` the bit operators, and
// `T(x)` converts a number to T; `T : __BuiltinFloatingPointType` (or IFloat) takes the float intrinsics,
// `T : IRangedValue` has `T.maxValue` and `T.minValue`. The checker types these on T; lowering emits the
// ordinary operator, conversion or intrinsic typed T, and specialization substitutes the concrete type, so
// the target sees the operation on int, float or float3.
#include <algorithm>

#include "CheckerImpl.h"
#include "CoreInterfaces.h"

namespace facet::compiler::sema {

namespace {

bool isGenericLike(const Type* t) {
    return t->kind == TypeKind::GenericParam || t->kind == TypeKind::Associated || t->kind == TypeKind::This;
}

}  // namespace

InterfaceDecl* Checker::coreDecl(CoreInterface c) {
    InterfaceDecl*& decl = m_coreDecls[uint32_t(c)];
    if (decl) return decl;
    decl = m_context.make<InterfaceDecl>();
    decl->name = Identifier(coreInterfaceName(c), SourceLoc{});
    DeclInfo& di = info(decl);
    di.state = DeclInfo::State::Resolved;
    di.type = types.declType(TypeKind::Interface, decl);
    CoreSet bases = coreInterfaceBases(c);
    for (uint32_t i = 0; i < kCoreInterfaceCount; ++i)
        if (bases & (CoreSet(1) << i)) di.bases.push_back(info(coreDecl(CoreInterface(i))).type);
    return decl;
}

bool Checker::coreOf(const Decl* decl, CoreInterface& out) const {
    for (uint32_t i = 0; i < kCoreInterfaceCount; ++i)
        if (m_coreDecls[i] && m_coreDecls[i] == decl) {
            out = CoreInterface(i);
            return true;
        }
    return false;
}

InterfaceDecl* Checker::coreDeclNamed(std::string_view name) {
    CoreInterface c;
    return coreInterfaceNamed(name, c) ? coreDecl(c) : nullptr;
}

void Checker::addBuiltinConformances(Type* type, std::vector<InterfaceDecl*>& out) {
    CoreSet set = builtinTypeConformances(type);
    for (uint32_t i = 0; i < kCoreInterfaceCount; ++i)
        if (set & (CoreSet(1) << i)) {
            InterfaceDecl* d = coreDecl(CoreInterface(i));
            if (std::find(out.begin(), out.end(), d) == out.end()) out.push_back(d);
        }
}

CoreSet Checker::coreSetOf(Type* type) {
    if (!isGenericLike(type)) return builtinTypeConformances(type);
    if (std::none_of(m_coreDecls, m_coreDecls + kCoreInterfaceCount, [](InterfaceDecl* d) { return d != nullptr; }))
        return 0;  // no core interface was named: no bound can be one
    std::vector<InterfaceDecl*> all;
    conformances(type, all);
    CoreSet set = 0;
    for (InterfaceDecl* i : all) {
        CoreInterface c;
        if (coreOf(i, c)) set |= coreBit(c);
    }
    return set;
}

Type* Checker::genericBinary(BinaryExpr* expr, Type* a, Type* b) {
    if (a != b || !isGenericLike(a)) return nullptr;
    CoreSet set = coreSetOf(a);
    switch (expr->op) {
        case BinaryOp::Add:
        case BinaryOp::Sub:
        case BinaryOp::Mul:
        case BinaryOp::Div:
        case BinaryOp::Mod: return set & coreBit(CoreInterface::IArithmetic) ? a : nullptr;
        case BinaryOp::Less:
        case BinaryOp::Greater:
        case BinaryOp::LessEqual:
        case BinaryOp::GreaterEqual:
        case BinaryOp::Equal:
        case BinaryOp::NotEqual: return set & coreBit(CoreInterface::IComparable) ? types.boolType() : nullptr;
        case BinaryOp::BitAnd:
        case BinaryOp::BitOr:
        case BinaryOp::BitXor:
        case BinaryOp::Shl:
        case BinaryOp::Shr: return set & coreBit(CoreInterface::IInteger) ? a : nullptr;
        default: return nullptr;
    }
}

Type* Checker::genericUnary(UnaryExpr* expr, Type* t) {
    if (!isGenericLike(t)) return nullptr;
    CoreSet set = coreSetOf(t);
    switch (expr->op) {
        case UnaryOp::Plus:
        case UnaryOp::Minus: return set & coreBit(CoreInterface::IArithmetic) ? t : nullptr;
        case UnaryOp::BitNot: return set & coreBit(CoreInterface::IInteger) ? t : nullptr;
        default: return nullptr;
    }
}

bool Checker::genericConvertible(Type* from, Type* to) {
    // `T(1)`, `T(x)` with T : IArithmetic: a number converted to T (Slang's `__init(int)` requirement and the
    // builtin types' conversions). `float(t)`, `int(t)` with t : __BuiltinArithmeticType: T to a number.
    if (isGenericLike(to) && from->kind == TypeKind::Scalar && from->scalar != ScalarKind::Bool)
        return (coreSetOf(to) & coreBit(CoreInterface::IArithmetic)) != 0;
    if (isGenericLike(from) && to->kind == TypeKind::Scalar)
        return (coreSetOf(from) & coreBit(CoreInterface::BuiltinArithmetic)) != 0;
    return false;
}

Type* Checker::genericIntrinsic(const Intrinsic& intrinsic, const std::vector<Type*>& args) {
    if (args.empty() || !isGenericLike(args[0])) return nullptr;
    for (Type* a : args)
        if (a != args[0]) return nullptr;
    CoreSet set = coreSetOf(args[0]);
    bool fits = false;
    switch (intrinsic.elements) {
        case ElementClass::Float:
            fits = (set & (coreBit(CoreInterface::IFloat) | coreBit(CoreInterface::BuiltinFloatingPoint))) != 0;
            break;
        case ElementClass::Numeric: fits = (set & coreBit(CoreInterface::IArithmetic)) != 0; break;
        case ElementClass::Integer: fits = (set & coreBit(CoreInterface::IInteger)) != 0; break;
        case ElementClass::Any: fits = false; break;
    }
    if (!fits) return nullptr;
    switch (intrinsic.pattern) {
        case IntrinsicPattern::Map1: return args.size() == 1 ? args[0] : nullptr;
        case IntrinsicPattern::Map2: return args.size() == 2 ? args[0] : nullptr;
        case IntrinsicPattern::Map3: return args.size() == 3 ? args[0] : nullptr;
        default: return nullptr;
    }
}

Type* Checker::rangedValue(Type* owner, std::string_view member) {
    if (member != "maxValue" && member != "minValue") return nullptr;
    if (owner->kind != TypeKind::Scalar && !isGenericLike(owner)) return nullptr;
    return coreSetOf(owner) & coreBit(CoreInterface::IRangedValue) ? owner : nullptr;
}

bool Checker::reportDerivativeRequest(const Node& at, std::string_view name) {
    // The autodiff attributes and modifiers (`[Differentiable]`, `no_diff`, `detach`) change nothing for code
    // that is never differentiated, and are accepted; these names ask for a derivative, which Facet cannot
    // generate.
    static constexpr std::string_view kDerivative[] = {"fwd_diff", "bwd_diff", "__fwd_diff", "__bwd_diff",
                                                       "DifferentialPair", "diffPair", "makePair"};
    if (std::find(std::begin(kDerivative), std::end(kDerivative), name) == std::end(kDerivative))
        return reportUnsupportedName(at, name);
    error(DiagCode::DerivativeNotSupported, at,
          "automatic differentiation ('" + std::string(name) +
              "') is not supported: Facet accepts the differentiability attributes and modifiers, but cannot "
              "generate derivatives");
    return true;
}

void Checker::checkCoreConformance(AggregateDecl* agg, uint32_t baseIndex, InterfaceDecl* iface) {
    CoreInterface c;
    if (!coreOf(iface, c) || userConformable(c)) return;
    error(DiagCode::CoreInterfaceConformance, *agg->bases[baseIndex],
          "a user type cannot conform to the core interface '" + std::string(coreInterfaceName(c)) +
              "' yet: it stands for the builtin operators of the scalar and vector types");
}

}  // namespace facet::compiler::sema
