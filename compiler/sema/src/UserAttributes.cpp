// User-defined attributes (Slang's user guide, "User Defined Attributes"): a struct named `NameAttribute`
// marked `[__AttributeUsage(_AttributeTargets.X)]` declares the attribute `[Name(args)]`, whose arguments
// are checked against the struct's fields in order. Code generation ignores them; they only annotate.
#include "CheckerImpl.h"

namespace facet::compiler::sema {

namespace {

// Slang's `_AttributeTargets` cases.
enum TargetBit : uint32_t { kStruct = 1, kVar = 2, kFunction = 4, kParam = 8, kEnumCase = 16, kAny = 31 };

uint32_t targetNamed(std::string_view name) {
    if (name == "Struct") return kStruct;
    if (name == "Var") return kVar;
    if (name == "Function") return kFunction;
    if (name == "Param") return kParam;
    if (name == "EnumCase") return kEnumCase;
    return 0;
}

/// The targets of `_AttributeTargets.X` or an `|` of them; 0 when the expression is neither.
uint32_t targetsOf(const Expr* e) {
    if (auto* bin = e->as<BinaryExpr>()) {
        if (bin->op != BinaryOp::BitOr) return 0;
        uint32_t l = targetsOf(bin->lhs), r = targetsOf(bin->rhs);
        return l && r ? l | r : 0;
    }
    const Expr* base = nullptr;
    std::string_view member;
    if (auto* m = e->as<MemberExpr>()) base = m->base, member = m->member.text();
    else if (auto* s = e->as<StaticMemberExpr>()) base = s->base, member = s->member.text();
    auto* name = base ? base->as<NameExpr>() : nullptr;
    if (!name || name->name.text() != "_AttributeTargets") return 0;
    return targetNamed(member);
}

const Attribute* usageOf(const Decl* decl) {
    for (const Attribute* a : decl->attributes)
        if (a->scope.text().empty() && a->name.text() == "__AttributeUsage") return a;
    return nullptr;
}

/// The target bit of the declaration an attribute is written on (0: a statement or another kind).
uint32_t targetBitOf(const Decl* decl) {
    if (!decl) return 0;
    switch (decl->kind) {
        case NodeKind::StructDecl:
            return kStruct;
        case NodeKind::VarDecl:
            return kVar;
        case NodeKind::ParamDecl:
            return kParam;
        case NodeKind::FuncDecl:
        case NodeKind::ConstructorDecl:
            return kFunction;
        case NodeKind::EnumCaseDecl:
            return kEnumCase;
        default:
            return 0;
    }
}

std::string targetWord(uint32_t bit) {
    switch (bit) {
        case kStruct: return "a struct";
        case kVar: return "a variable";
        case kParam: return "a parameter";
        case kFunction: return "a function";
        default: return "an enum case";
    }
}

}  // namespace

bool Checker::checkAttributeUsage(Attribute* usage) {
    if (usage->scope.text().empty() == false || usage->name.text() != "__AttributeUsage") return false;
    // `_AttributeTargets.Var` names no declaration in Facet: the arguments are read by their shape, and their
    // nodes get the error type (every expression is typed; these generate no code).
    for (Expr* arg : usage->args) typeSubtree(arg);
    if (usage->args.size() != 1 || !targetsOf(usage->args[0]))
        error(DiagCode::AttributeUsageTarget, *usage,
              "'__AttributeUsage' takes one '_AttributeTargets' case (Struct, Var, Function, Param or EnumCase), "
              "or several joined with '|'");
    return true;
}

bool Checker::checkUserAttribute(Attribute* attribute, const Decl* target) {
    if (!attribute->scope.text().empty()) return false;
    std::string structName = std::string(attribute->name.text()) + "Attribute";
    Found found = lookupName(structName);
    StructDecl* decl = nullptr;
    for (Decl* d : found.decls)
        if (auto* s = d->as<StructDecl>(); s && usageOf(s)) decl = s;
    if (!decl) return false;
    const Attribute* usage = usageOf(decl);
    uint32_t allowed = usage->args.size() == 1 ? targetsOf(usage->args[0]) : kAny;
    uint32_t bit = targetBitOf(target);
    // Slang's variables and parameters are both VarDeclBase: `Var` and `Param` attributes apply to either.
    if (allowed & (kVar | kParam)) allowed |= kVar | kParam;
    if (bit && allowed && !(allowed & bit))
        error(DiagCode::AttributeTarget, *attribute,
              "attribute '" + std::string(attribute->name.text()) + "' (declared by '" + structName +
                  "') cannot be applied to " + targetWord(bit));
    std::vector<VarDecl*> fields;
    for (Decl* m : decl->members)
        if (auto* v = m->as<VarDecl>(); v && !v->modifiers.has(ModifierKind::Static)) fields.push_back(v);
    if (attribute->args.size() != fields.size()) {
        error(DiagCode::AttributeArguments, *attribute,
              "attribute '" + std::string(attribute->name.text()) + "' takes " + std::to_string(fields.size()) +
                  " argument" + (fields.size() == 1 ? "" : "s") + " (the fields of '" + structName + "'), not " +
                  std::to_string(attribute->args.size()));
        for (Expr* arg : attribute->args) checkExpr(arg);
        return true;
    }
    for (size_t i = 0; i < fields.size(); ++i) {
        resolveHeader(fields[i]);
        checkExprAs(attribute->args[i], info(fields[i]).type, "attribute argument");
    }
    return true;
}

}  // namespace facet::compiler::sema
