// Interface-typed values (Slang's existentials): which conversions make one, and `is` / `as` on them. How
// they are represented and dispatched is lowering's concern (compiler/lower/src/LowerExistentials.cpp).
#include "CheckerImpl.h"
#include "facet/compiler/sema/Conversions.h"

namespace facet::compiler::sema {

namespace {
std::string quoted(std::string_view s) { return "'" + std::string(s) + "'"; }

// Dearer than any ordinary conversion, so an overload taking the concrete type (or a generic) wins.
constexpr int kExistentialCost = 200;

bool isGenericLike(const Type* t) {
    return t->kind == TypeKind::GenericParam || t->kind == TypeKind::Associated || t->kind == TypeKind::This;
}
}  // namespace

int Checker::existentialCost(Type* from, Type* to) {
    if (to->kind != TypeKind::Interface || from->isError()) return kNoConversion;
    if (from == to) return 0;
    if (from->kind == TypeKind::Interface || from->kind == TypeKind::TypeOf || from->kind == TypeKind::Overloads ||
        from->kind == TypeKind::Void || from->kind == TypeKind::Namespace)
        return kNoConversion;
    if (from->kind == TypeKind::Struct) resolveHeader(from->decl);
    // A generic value converts when its bounds say it conforms; lowering then reports that it cannot box it
    // (E0431) rather than overload resolution failing somewhere else.
    return conformsTo(from, static_cast<InterfaceDecl*>(to->decl)) ? kExistentialCost : kNoConversion;
}

int Checker::valueConversionCost(Type* from, Type* to) {
    int cost = conversionCost(from, to);
    if (cost < kNoConversion) return cost;
    if (isOptional(to) && !from->isError()) {
        if (from == noneType()) return 1;                     // `none`
        if (from == to->element) return kExistentialCost;     // a T wrapped (Slang converts it implicitly)
        return kNoConversion;
    }
    if (to->kind != TypeKind::Interface) return cost;
    return existentialCost(from, to);
}

Type* Checker::optionalMember(Type* optional, Identifier member) {
    if (member.text() == "hasValue") return types.boolType();
    if (member.text() == "value" && optional->element && optional->element->kind != TypeKind::Void) return optional->element;
    error(DiagCode::NoSuchMember, SourceSpan{member.loc, uint32_t(member.text().size())},
          quoted(typeName(optional)) + " has no member named " + quoted(member.text()) + " (it has 'hasValue' and 'value')");
    return types.errorType();
}

Type* Checker::checkOptionalComparison(BinaryExpr* e, Type* a, Type* b) {
    if (a->isError() || b->isError()) return types.boolType();
    const bool compare = e->op == BinaryOp::Equal || e->op == BinaryOp::NotEqual;
    if (!compare || !((isOptional(a) && b == noneType()) || (isOptional(b) && a == noneType())))
        error(DiagCode::OptionalOperation, *e,
              "an Optional is only compared with 'none' ('o != none'), not " + quoted(typeName(a)) + " " +
                  std::string(compare ? (e->op == BinaryOp::Equal ? "==" : "!=") : "with this operator") + " " + quoted(typeName(b)));
    return types.boolType();
}

Type* Checker::checkTypeTest(TypeTestExpr* test) {
    Type* value = checkValue(test->value);
    Type* target = resolveType(test->targetType);
    Type* result = test->isAs ? (target->isError() ? target : types.resource(ResourceKind::Optional, target)) : types.boolType();
    if (value->isError() || target->isError()) return result;
    if (value->kind == TypeKind::Interface) {
        if (target->kind == TypeKind::Interface || isGenericLike(target) ||
            !conformsTo(target, static_cast<InterfaceDecl*>(value->decl)))
            error(DiagCode::TypeTestNotInterface, *test->targetType,
                  quoted(typeName(target)) + " is not a concrete type conforming to " + quoted(typeName(value)) +
                      ", so a value of type " + quoted(typeName(value)) + " is never one");
    } else if (!isGenericLike(value)) {
        error(DiagCode::TypeTestNotInterface, *test->value,
              std::string("'") + (test->isAs ? "as" : "is") + "' needs a value of interface or generic type, not " +
                  quoted(typeName(value)));
    }
    return result;
}

void Checker::checkIfLet(IfStmt* s) {
    VarDecl* var = s->binding;
    Type* t = var->init ? checkValue(var->init) : types.errorType();
    if (!t->isError() && !isOptional(t))
        error(DiagCode::OptionalOperation, *var->init,
              "'if (let " + std::string(var->name.text()) + " = ...)' needs an Optional value (such as 'v as T'), not " +
                  quoted(typeName(t)));
    DeclInfo& di = info(var);
    di.type = isOptional(t) && t->element && t->element->kind != TypeKind::Void ? t->element : types.errorType();
    di.state = DeclInfo::State::Resolved;
    di.bodyChecked = true;
    pushScope();
    di.headerScope = scope;
    declare(scope, var);
    checkStmt(s->thenStmt);
    popScope();
    checkStmt(s->elseStmt);
}

}  // namespace facet::compiler::sema
