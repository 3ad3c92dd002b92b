// Interface-typed values (Slang's existentials) in function bodies: locals, parameters, results, struct fields.
//
// Lowering leaves them as values of the Interface type: `convert I v` boxes a concrete value, a call of a
// requirement on one is a WitnessCall whose subject is the interface. This step, run once the whole module is
// lowered, gives them Slang's tagged representation and dynamic dispatch:
//   - a value of interface I is `uint[1 + K]`: word 0 is the conformance ID of its concrete type, words 1..K
//     the concrete value's bits (K words: [anyValueSize(N)] gives N bytes; without it, the largest type
//     stored in an I anywhere in the program decides);
//   - conformance IDs are the types stored in an I anywhere in the program, numbered in order of appearance;
//   - boxing calls `$pack.I.T`, unboxing `$unpack.I.T`, and a requirement call `$dispatch.I.req`, a switch on
//     the ID that unboxes the value, calls the concrete type's witness (a WitnessCall specialization resolves)
//     and, for a [mutating] requirement, boxes the changed value back.
//   - `Optional<T>` (what `v as T` gives) is `uint[1 + words(T)]`: word 0 is hasValue, then T's words, so
//     `v as T` copies the payload's prefix when v's ID is T's; `none` is all zeros.
// When every value in a slot has one concrete type the switch has one case; the targets' compilers fold it.
// Interface-typed shader parameters (uniform globals and entry-point parameters) are specialized from the host
// instead and are left as they are here.
#include <algorithm>
#include <functional>

#include "LowererImpl.h"

namespace facet::compiler::lower {

namespace {

bool mentionsAbstractType(const Type* t, int depth = 0) {
    if (!t || depth > 64) return false;
    if (t->kind == TypeKind::This || t->kind == TypeKind::Associated || t->kind == TypeKind::GenericParam) return true;
    if (mentionsAbstractType(t->element, depth + 1) || mentionsAbstractType(t->base, depth + 1)) return true;
    for (const GenericArg& a : t->args)
        if (mentionsAbstractType(a.type, depth + 1)) return true;
    return false;
}

bool mentionsInterface(const Type* t, int depth = 0) {
    if (!t || depth > 64) return false;
    if (t->kind == TypeKind::Interface) return true;
    if (t->kind == TypeKind::Array) return mentionsInterface(t->element, depth + 1);
    return false;
}

std::string quoted(std::string_view s) { return "'" + std::string(s) + "'"; }

}  // namespace

class ExistentialLowering {
public:
    explicit ExistentialLowering(Lowerer& lowerer)
        : m_l(lowerer), m_types(lowerer.m_types), m_module(*lowerer.m_module), m_diagnostics(lowerer.m_diagnostics) {}

    void run();

private:
    struct Conformer {
        Type* type = nullptr;
        uint32_t id = 0;
        uint32_t words = 0;
        SourceLoc boxedAt;  // where a value of it is first boxed
        ir::Function* pack = nullptr;
        ir::Function* unpack = nullptr;
    };
    struct Existential {
        Type* iface = nullptr;
        const InterfaceDecl* decl = nullptr;
        std::vector<Conformer> conformers;
        uint32_t words = 0;  // payload words
        Type* rep = nullptr;
        std::map<const Decl*, ir::Function*> dispatchers;
        Conformer* find(Type* t) {
            for (Conformer& c : conformers)
                if (c.type == t) return &c;
            return nullptr;
        }
    };

    struct OptionalRep {
        Type* element = nullptr;
        uint32_t words = 0;
        bool valid = true;
        Type* rep = nullptr;
        ir::Function* wrap = nullptr;   // T -> Optional<T>
        ir::Function* value = nullptr;  // Optional<T> -> T
    };
    static bool isOptional(const Type* t) { return Lowerer::isOptionalType(t); }
    /// Notes the Optional<T> types in `t` (diagnosed at `loc` when T has no fixed bits).
    void noteType(Type* t, SourceLoc loc);
    ir::Function* optionalWrap(OptionalRep& o);
    ir::Function* optionalValue(OptionalRep& o);
    ir::Function* asFunction(Existential& x, Conformer& c, OptionalRep& o);
    ir::Expr* lowerOptionalOp(ir::Expr* e, Type* valueType, Type* rhsType);

    Existential& existentialOf(Type* iface);
    Type* mapType(Type* t);
    /// The 32-bit words a value of `t` takes; false (diagnosed at `loc`) when it has no fixed bits.
    bool wordsOf(Type* t, uint32_t& words, std::string& why, int depth = 0);
    void collect(ir::Expr* e);
    void collectStmt(ir::Stmt* s);
    void addConformer(Type* iface, Type* from, SourceLoc loc);
    /// `[anyValueSize(N)]` on the interface: the payload is N bytes, and every boxed type must fit in it.
    void applyAnyValueSize(Existential& x);

    // Building code.
    ir::Expr* expr(ExprOp op, Type* type, SourceLoc loc) { return m_module.newExpr(op, type, loc); }
    ir::Expr* uintConst(uint32_t v, SourceLoc loc) {
        ir::Expr* e = expr(ExprOp::ConstInt, m_types.uintType(), loc);
        e->intValue = v;
        return e;
    }
    ir::Expr* wrap(ExprOp op, Type* type, ir::Expr* operand) {
        ir::Expr* e = expr(op, type, operand->loc);
        e->operands.push_back(operand);
        return e;
    }
    ir::Expr* paramRef(ir::Function& f, uint32_t index, SourceLoc loc) {
        ir::Expr* e = expr(ExprOp::ParamRef, f.params[index].type, loc);
        e->index = index;
        return e;
    }
    ir::Expr* indexed(ir::Expr* base, Type* elementType, uint32_t i) {
        ir::Expr* e = expr(ExprOp::Index, elementType, base->loc);
        e->operands = {base, uintConst(i, base->loc)};
        return e;
    }
    /// Appends the words of `value` (of type t) to `out`; `makeValue` re-reads the value (a parameter path).
    void packWords(Type* t, const std::function<ir::Expr*()>& value, std::vector<ir::Expr*>& out);
    ir::Expr* unpackWords(Type* t, const std::function<ir::Expr*(uint32_t)>& word, uint32_t& next, SourceLoc loc);
    ir::Function* newHelper(std::string name, Type* result);
    void buildPackers(Existential& x);
    ir::Function* dispatcher(Existential& x, ir::Expr* call);

    // Rewriting.
    bool isParameterRooted(const ir::Expr* e) const;
    void rewrite(ir::Expr*& e);
    void rewriteStmt(ir::Stmt* s);

    Lowerer& m_l;
    TypeContext& m_types;
    ir::Module& m_module;
    DiagnosticSink& m_diagnostics;
    std::map<Type*, Existential> m_existentials;
    std::map<Type*, OptionalRep> m_optionals;  // by element type
    std::map<std::pair<Type*, Type*>, ir::Function*> m_asFunctions;  // by (interface, T)
    std::vector<Type*> m_order;
    ir::Function* m_current = nullptr;
    size_t m_userFunctions = 0;
};

ExistentialLowering::Existential& ExistentialLowering::existentialOf(Type* iface) {
    auto [it, fresh] = m_existentials.try_emplace(iface);
    if (fresh) {
        it->second.iface = iface;
        it->second.decl = static_cast<const InterfaceDecl*>(iface->decl);
        m_order.push_back(iface);
    }
    return it->second;
}

Type* ExistentialLowering::mapType(Type* t) {
    if (!t) return t;
    if (t->kind == TypeKind::Interface) {
        auto it = m_existentials.find(t);
        return it != m_existentials.end() && it->second.rep ? it->second.rep : t;
    }
    if (isOptional(t)) {
        auto it = m_optionals.find(t->element);
        return it != m_optionals.end() && it->second.rep ? it->second.rep : t;
    }
    if (t->kind == TypeKind::Array && (mentionsInterface(t) || isOptional(t->element)))
        return m_types.array(mapType(t->element), t->count);
    return t;
}

bool ExistentialLowering::wordsOf(Type* t, uint32_t& words, std::string& why, int depth) {
    if (depth > 32) return why = "it nests too deep", false;
    switch (t->kind) {
        case TypeKind::Scalar:
        case TypeKind::Vector:
        case TypeKind::Matrix: {
            const ScalarKind s = t->scalar;
            if (s != ScalarKind::Bool && s != ScalarKind::Int && s != ScalarKind::UInt && s != ScalarKind::Float)
                return why = std::string("it holds a '") + ast::scalarName(s) + "' (only 32-bit and bool data is boxed)", false;
            if (t->hasSymbolicDims()) return why = "its size is generic", false;
            words += elementCount(t);
            return true;
        }
        case TypeKind::Enum: words += 1; return true;
        case TypeKind::Array: {
            if (!t->count.isConst()) return why = "it holds an array without a constant size", false;
            uint32_t one = 0;
            if (!wordsOf(t->element, one, why, depth + 1)) return false;
            words += one * uint32_t(t->count.value);
            return true;
        }
        case TypeKind::Struct: {
            for (Type* f : m_l.fieldTypes(t))
                if (!wordsOf(f, words, why, depth + 1)) return false;
            return true;
        }
        case TypeKind::Resource: return why = "it holds a resource ('" + ast::typeName(t) + "')", false;
        case TypeKind::Interface: return why = "it holds an interface-typed value", false;
        default: return why = "its type '" + ast::typeName(t) + "' has no fixed bits", false;
    }
}

void ExistentialLowering::addConformer(Type* iface, Type* from, SourceLoc loc) {
    Existential& x = existentialOf(iface);
    if (from == iface || x.find(from)) return;
    // An interface-typed shader parameter is checked as a generic parameter of its own, whose parent is the
    // parameter (sema SpecializationParams.cpp): copying it is E0436, as for one of interface type.
    if (from->kind == TypeKind::GenericParam && from->decl && from->decl->parent &&
        (from->decl->parent->is<ast::VarDecl>() || from->decl->parent->is<ast::ParamDecl>())) {
        m_diagnostics.report(DiagCode::ExistentialShaderParameter, SourceSpan{loc, 1},
                             "an interface-typed shader parameter of type " + quoted(ast::typeName(iface)) +
                                 " can only be called here, not copied into an interface-typed value");
        return;
    }
    if (from->kind == TypeKind::GenericParam || from->kind == TypeKind::Associated || from->kind == TypeKind::This ||
        mentionsAbstractType(from)) {
        m_diagnostics.report(DiagCode::ExistentialFromGeneric, SourceSpan{loc, 1},
                             "a value of generic type " + quoted(ast::typeName(from)) + " cannot be stored in a value of interface type " +
                                 quoted(ast::typeName(iface)) + "; make the slot generic too ('<T : " + ast::typeName(iface) + ">')");
        return;
    }
    uint32_t words = 0;
    std::string why;
    if (!wordsOf(from, words, why)) {
        m_diagnostics.report(DiagCode::ExistentialOpaque, SourceSpan{loc, 1},
                             "a value of type " + quoted(ast::typeName(from)) + " cannot be stored in a value of interface type " +
                                 quoted(ast::typeName(iface)) + ": " + why);
        return;
    }
    Conformer c;
    c.type = from;
    c.id = uint32_t(x.conformers.size());
    c.words = words;
    c.boxedAt = loc;
    x.conformers.push_back(c);
}

void ExistentialLowering::collect(ir::Expr* e) {
    if (!e) return;
    for (ir::Expr* o : e->operands) collect(o);
    if (e->op == ExprOp::Convert && e->type && e->type->kind == TypeKind::Interface && !e->operands.empty())
        addConformer(e->type, e->operands[0]->type, e->loc);
    if (e->type && e->type->kind == TypeKind::Interface) existentialOf(e->type);
    noteType(e->type, e->loc);
}

void ExistentialLowering::noteType(Type* t, SourceLoc loc) {
    while (t && t->kind == TypeKind::Array) t = t->element;
    if (!isOptional(t) || m_optionals.count(t->element)) return;
    OptionalRep& o = m_optionals[t->element];
    o.element = t->element;
    std::string why;
    if (o.element && o.element->kind != TypeKind::Void && !wordsOf(o.element, o.words, why)) {
        o.valid = false;
        m_diagnostics.report(DiagCode::ExistentialOpaque, SourceSpan{loc, 1},
                             "an Optional<" + ast::typeName(o.element) + "> cannot be made: " + why);
        return;
    }
    o.rep = m_types.array(m_types.uintType(), IntVal::constant(1 + o.words));
}

ir::Function* ExistentialLowering::optionalWrap(OptionalRep& o) {
    if (o.wrap) return o.wrap;
    o.wrap = newHelper("$optional.wrap." + ast::typeName(o.element), o.rep);
    o.wrap->params.push_back(ir::Param{"value", o.element});
    ir::Expr* built = expr(ExprOp::Construct, o.rep, SourceLoc{});
    built->operands.push_back(uintConst(1, SourceLoc{}));
    ir::Function* f = o.wrap;
    packWords(o.element, [&] { return paramRef(*f, 0, SourceLoc{}); }, built->operands);
    ir::Stmt* ret = m_module.newStmt(StmtOp::Return, SourceLoc{});
    ret->expr = built;
    f->body->children.push_back(ret);
    return f;
}

ir::Function* ExistentialLowering::optionalValue(OptionalRep& o) {
    if (o.value) return o.value;
    o.value = newHelper("$optional.value." + ast::typeName(o.element), o.element);
    o.value->params.push_back(ir::Param{"optional", o.rep});
    ir::Function* f = o.value;
    uint32_t next = 1;
    ir::Stmt* ret = m_module.newStmt(StmtOp::Return, SourceLoc{});
    ret->expr = unpackWords(o.element, [&](uint32_t i) { return indexed(paramRef(*f, 0, SourceLoc{}), m_types.uintType(), i); },
                            next, SourceLoc{});
    f->body->children.push_back(ret);
    return f;
}

ir::Function* ExistentialLowering::asFunction(Existential& x, Conformer& c, OptionalRep& o) {
    ir::Function*& f = m_asFunctions[{x.iface, c.type}];
    if (f) return f;
    // The boxed value's payload holds T's words first (packWords), so the Optional copies that prefix.
    f = newHelper("$as." + ast::typeName(x.iface) + "." + ast::typeName(c.type), o.rep);
    f->params.push_back(ir::Param{"boxed", x.rep});
    ir::Expr* built = expr(ExprOp::Construct, o.rep, SourceLoc{});
    ir::Expr* same = expr(ExprOp::Binary, m_types.boolType(), SourceLoc{});
    same->binaryOp = BinaryOp::Equal;
    same->operands = {indexed(paramRef(*f, 0, SourceLoc{}), m_types.uintType(), 0), uintConst(c.id, SourceLoc{})};
    built->operands.push_back(wrap(ExprOp::Convert, m_types.uintType(), same));
    for (uint32_t i = 1; i <= o.words; ++i) built->operands.push_back(indexed(paramRef(*f, 0, SourceLoc{}), m_types.uintType(), i));
    ir::Stmt* ret = m_module.newStmt(StmtOp::Return, SourceLoc{});
    ret->expr = built;
    f->body->children.push_back(ret);
    return f;
}

void ExistentialLowering::collectStmt(ir::Stmt* s) {
    if (!s) return;
    collect(s->expr);
    collect(s->step);
    collectStmt(s->init);
    collectStmt(s->body);
    collectStmt(s->elseBody);
    for (ir::Stmt* c : s->children) collectStmt(c);
}

void ExistentialLowering::applyAnyValueSize(Existential& x) {
    for (const Attribute* a : x.decl->attributes) {
        if (a->name.text() != "anyValueSize" || a->args.size() != 1) continue;
        int64_t bytes = 0;
        if (!m_l.constantValue(a->args[0], bytes) || bytes < 0 || bytes > 4096) {
            m_diagnostics.report(DiagCode::ExistentialTooLarge, a->span,
                                 "[anyValueSize] takes a constant number of bytes from 0 to 4096");
            return;
        }
        const uint32_t limit = uint32_t((bytes + 3) / 4);
        for (const Conformer& c : x.conformers)
            if (c.words > limit)
                m_diagnostics.report(DiagCode::ExistentialTooLarge, SourceSpan{c.boxedAt, 1},
                                     "a value of type " + quoted(ast::typeName(c.type)) + " (" + std::to_string(c.words * 4) +
                                         " bytes) does not fit in interface " + quoted(ast::typeName(x.iface)) +
                                         ", whose [anyValueSize] is " + std::to_string(bytes) + " bytes");
        x.words = limit;
        return;
    }
}

ir::Function* ExistentialLowering::newHelper(std::string name, Type* result) {
    ir::Function* f = m_module.newFunction();
    f->name = name;
    f->qualifiedName = std::move(name);
    f->result = result;
    f->body = m_module.newStmt(StmtOp::Block, SourceLoc{});
    m_module.functions.push_back(f);
    return f;
}

void ExistentialLowering::packWords(Type* t, const std::function<ir::Expr*()>& value, std::vector<ir::Expr*>& out) {
    Type* u = m_types.uintType();
    switch (t->kind) {
        case TypeKind::Scalar:
            if (t->scalar == ScalarKind::Float) {
                ir::Expr* e = wrap(ExprOp::Intrinsic, u, value());
                e->name = "asuint";
                out.push_back(e);
            } else {
                out.push_back(t->scalar == ScalarKind::UInt ? value() : wrap(ExprOp::Convert, u, value()));
            }
            return;
        case TypeKind::Enum: out.push_back(wrap(ExprOp::Convert, u, value())); return;
        case TypeKind::Vector:
            for (uint32_t i = 0; i < t->cols; ++i)
                packWords(m_types.scalar(t->scalar), [&] { return indexed(value(), m_types.scalar(t->scalar), i); }, out);
            return;
        case TypeKind::Matrix: {
            Type* row = m_types.vector(t->scalar, t->cols);
            for (uint32_t r = 0; r < t->rows; ++r) packWords(row, [&] { return indexed(value(), row, r); }, out);
            return;
        }
        case TypeKind::Array:
            for (uint32_t i = 0; i < uint32_t(t->count.value); ++i)
                packWords(t->element, [&] { return indexed(value(), t->element, i); }, out);
            return;
        case TypeKind::Struct: {
            std::vector<Type*> fields = m_l.fieldTypes(t);
            StructDecl* decl = m_l.structOf(t);
            ir::StructDef* def = decl ? m_module.structOf[decl] : nullptr;
            for (uint32_t i = 0; i < fields.size(); ++i)
                packWords(fields[i], [&] {
                    ir::Expr* f = wrap(ExprOp::Field, fields[i], value());
                    f->index = i;
                    if (def && i < def->fields.size()) f->name = def->fields[i].name;
                    return f;
                }, out);
            return;
        }
        default: return;  // refused by wordsOf
    }
}

ir::Expr* ExistentialLowering::unpackWords(Type* t, const std::function<ir::Expr*(uint32_t)>& word, uint32_t& next,
                                           SourceLoc loc) {
    switch (t->kind) {
        case TypeKind::Scalar: {
            ir::Expr* w = word(next++);
            if (t->scalar == ScalarKind::UInt) return w;
            if (t->scalar == ScalarKind::Float) {
                ir::Expr* e = wrap(ExprOp::Intrinsic, t, w);
                e->name = "asfloat";
                return e;
            }
            if (t->scalar == ScalarKind::Bool) {
                ir::Expr* e = expr(ExprOp::Binary, t, loc);
                e->binaryOp = BinaryOp::NotEqual;
                e->operands = {w, uintConst(0, loc)};
                return e;
            }
            return wrap(ExprOp::Convert, t, w);
        }
        case TypeKind::Enum: return wrap(ExprOp::Convert, t, word(next++));
        case TypeKind::Vector:
        case TypeKind::Matrix: {
            ir::Expr* e = expr(ExprOp::Construct, t, loc);
            for (uint32_t i = 0; i < elementCount(t); ++i)
                e->operands.push_back(unpackWords(m_types.scalar(t->scalar), word, next, loc));
            return e;
        }
        case TypeKind::Array: {
            ir::Expr* e = expr(ExprOp::Construct, t, loc);
            for (int64_t i = 0; i < t->count.value; ++i) e->operands.push_back(unpackWords(t->element, word, next, loc));
            return e;
        }
        case TypeKind::Struct: {
            ir::Expr* e = expr(ExprOp::Construct, t, loc);
            for (Type* f : m_l.fieldTypes(t)) e->operands.push_back(unpackWords(f, word, next, loc));
            return e;
        }
        default: return expr(ExprOp::Construct, t, loc);
    }
}

void ExistentialLowering::buildPackers(Existential& x) {
    const std::string iname = ast::typeName(x.iface);
    for (Conformer& c : x.conformers) {
        const std::string cname = ast::typeName(c.type);
        c.pack = newHelper("$pack." + iname + "." + cname, x.rep);
        c.pack->params.push_back(ir::Param{"value", c.type});
        ir::Expr* built = expr(ExprOp::Construct, x.rep, SourceLoc{});
        built->operands.push_back(uintConst(c.id, SourceLoc{}));
        packWords(c.type, [&] { return paramRef(*c.pack, 0, SourceLoc{}); }, built->operands);
        while (built->operands.size() < 1 + x.words) built->operands.push_back(uintConst(0, SourceLoc{}));
        ir::Stmt* ret = m_module.newStmt(StmtOp::Return, SourceLoc{});
        ret->expr = built;
        c.pack->body->children.push_back(ret);

        c.unpack = newHelper("$unpack." + iname + "." + cname, c.type);
        c.unpack->params.push_back(ir::Param{"boxed", x.rep});
        uint32_t next = 1;
        ir::Function* unpack = c.unpack;
        ir::Stmt* uret = m_module.newStmt(StmtOp::Return, SourceLoc{});
        uret->expr = unpackWords(c.type, [&](uint32_t i) { return indexed(paramRef(*unpack, 0, SourceLoc{}), m_types.uintType(), i); },
                                 next, SourceLoc{});
        c.unpack->body->children.push_back(uret);
    }
}

ir::Function* ExistentialLowering::dispatcher(Existential& x, ir::Expr* call) {
    auto* req = static_cast<const CallableDecl*>(call->decl);
    if (auto it = x.dispatchers.find(req); it != x.dispatchers.end()) return it->second;
    const bool mutating = std::any_of(req->attributes.begin(), req->attributes.end(),
                                      [](const Attribute* a) { return a->name.text() == "mutating"; });
    ir::Function* f = newHelper("$dispatch." + ast::typeName(x.iface) + "." + std::string(req->name.text()), call->type);
    x.dispatchers[req] = f;
    ir::Param self{"self", x.rep};
    self.direction = mutating ? ir::ParamDirection::InOut : ir::ParamDirection::In;
    f->params.push_back(self);
    for (size_t i = 1; i < call->operands.size(); ++i) {
        ir::Param p{"a" + std::to_string(i), call->operands[i]->type};
        const size_t pi = i - 1;
        if (pi < req->params.size()) {
            const ModifierSet& m = req->params[pi]->modifiers;
            if (m.has(ModifierKind::InOut)) p.direction = ir::ParamDirection::InOut;
            else if (m.has(ModifierKind::Out)) p.direction = ir::ParamDirection::Out;
        }
        f->params.push_back(p);
    }
    ir::Stmt* sw = m_module.newStmt(StmtOp::Switch, call->loc);
    // Switched on as an int: the targets print case labels as int literals.
    sw->expr = wrap(ExprOp::Convert, m_types.intType(), indexed(paramRef(*f, 0, call->loc), m_types.uintType(), 0));
    const bool isVoid = !call->type || call->type->kind == TypeKind::Void;
    for (Conformer& c : x.conformers) {
        ir::Stmt* label = m_module.newStmt(StmtOp::Case, call->loc);
        label->caseValue = c.id;
        sw->children.push_back(label);
        ir::Local* value = m_module.newLocal(*f, "value", c.type, nullptr);
        ir::Stmt* var = m_module.newStmt(StmtOp::Var, call->loc);
        var->local = value;
        ir::Expr* unboxed = expr(ExprOp::Call, c.type, call->loc);
        unboxed->callee = c.unpack;
        unboxed->operands.push_back(paramRef(*f, 0, call->loc));
        var->expr = unboxed;
        ir::Stmt* block = m_module.newStmt(StmtOp::Block, call->loc);
        block->children.push_back(var);
        ir::Expr* w = expr(ExprOp::WitnessCall, call->type, call->loc);
        w->decl = call->decl;
        w->iface = call->iface;
        w->subject = c.type;
        w->ifaceArgs = call->ifaceArgs;
        ir::Expr* ref = expr(ExprOp::LocalRef, c.type, call->loc);
        ref->local = value;
        w->operands.push_back(ref);
        for (uint32_t i = 1; i < f->params.size(); ++i) w->operands.push_back(paramRef(*f, i, call->loc));
        ir::Local* result = nullptr;
        if (!isVoid) {
            result = m_module.newLocal(*f, "result", call->type, nullptr);
            ir::Stmt* rv = m_module.newStmt(StmtOp::Var, call->loc);
            rv->local = result;
            rv->expr = w;
            block->children.push_back(rv);
        } else {
            ir::Stmt* ev = m_module.newStmt(StmtOp::Eval, call->loc);
            ev->expr = w;
            block->children.push_back(ev);
        }
        if (mutating) {
            // The changed value boxed back into the caller's.
            ir::Expr* boxed = expr(ExprOp::Call, x.rep, call->loc);
            boxed->callee = c.pack;
            ir::Expr* again = expr(ExprOp::LocalRef, c.type, call->loc);
            again->local = value;
            boxed->operands.push_back(again);
            ir::Expr* store = expr(ExprOp::Assign, x.rep, call->loc);
            store->operands = {paramRef(*f, 0, call->loc), boxed};
            ir::Stmt* ev = m_module.newStmt(StmtOp::Eval, call->loc);
            ev->expr = store;
            block->children.push_back(ev);
        }
        ir::Stmt* ret = m_module.newStmt(StmtOp::Return, call->loc);
        if (result) {
            ir::Expr* r = expr(ExprOp::LocalRef, call->type, call->loc);
            r->local = result;
            ret->expr = r;
        }
        block->children.push_back(ret);
        sw->children.push_back(block);
    }
    f->body->children.push_back(sw);
    // An ID no conformance has (a value never boxed, or a wrong createDynamicObject ID): the zero value.
    ir::Stmt* fallback = m_module.newStmt(StmtOp::Return, call->loc);
    if (!isVoid) fallback->expr = m_l.zeroValue(call->type, call->loc);
    f->body->children.push_back(fallback);
    return f;
}

bool ExistentialLowering::isParameterRooted(const ir::Expr* e) const {
    while (e && (e->op == ExprOp::Field || e->op == ExprOp::Index || e->op == ExprOp::Deref) && !e->operands.empty())
        e = e->operands[0];
    if (!e) return false;
    if (e->op == ExprOp::GlobalRef && e->global)
        return e->global->kind == ir::GlobalKind::Uniform || e->global->kind == ir::GlobalKind::CBufferMember;
    if (e->op == ExprOp::ParamRef && m_current && e->index < m_current->params.size())
        return m_current->params[e->index].isUniform;
    return false;
}

void ExistentialLowering::rewrite(ir::Expr*& e) {
    if (!e) return;
    // A call on an interface-typed shader parameter: specialized from the host, not here.
    if (e->op == ExprOp::WitnessCall && e->subject && e->subject->kind == TypeKind::Interface && !e->operands.empty() &&
        isParameterRooted(e->operands[0])) {
        for (size_t i = 1; i < e->operands.size(); ++i) rewrite(e->operands[i]);
        return;
    }
    if (e->type && e->type->kind == TypeKind::Interface && isParameterRooted(e)) {
        m_diagnostics.report(DiagCode::ExistentialShaderParameter, SourceSpan{e->loc, 1},
                             "an interface-typed shader parameter of type " + quoted(ast::typeName(e->type)) +
                                 " can only be called here, not copied into an interface-typed value");
        return;
    }
    Type* valueType = e->operands.empty() ? nullptr : e->operands[0]->type;  // before rewriting
    Type* rhsType = e->operands.size() < 2 ? nullptr : e->operands[1]->type;
    for (ir::Expr*& o : e->operands) rewrite(o);
    Type* original = e->type;
    e->type = mapType(e->type);
    if (e->op == ExprOp::Convert && original && original->kind == TypeKind::Interface && !e->operands.empty()) {
        ir::Expr* operand = e->operands[0];
        if (operand->type == e->type) {
            e = operand;  // the same interface
            return;
        }
        Existential& x = m_existentials[original];
        Conformer* c = x.find(operand->type);
        if (!c) return;  // diagnosed when collected
        ir::Expr* call = expr(ExprOp::Call, x.rep, e->loc);
        call->callee = c->pack;
        call->operands.push_back(operand);
        e = call;
        return;
    }
    if (e->op == ExprOp::Convert && isOptional(original) && !e->operands.empty()) {
        auto it = m_optionals.find(original->element);
        if (it == m_optionals.end() || !it->second.valid) return;
        OptionalRep& o = it->second;
        ir::Expr* operand = e->operands[0];
        if (operand->type == o.rep) {
            e = operand;
            return;
        }
        if (isOptional(valueType)) {  // `none` (Optional<void>) to Optional<T>: all zeros
            ir::Expr* zero = expr(ExprOp::Construct, o.rep, e->loc);
            for (uint32_t i = 0; i < 1 + o.words; ++i) zero->operands.push_back(uintConst(0, e->loc));
            e = zero;
            return;
        }
        ir::Expr* call = expr(ExprOp::Call, o.rep, e->loc);
        call->callee = optionalWrap(o);
        call->operands.push_back(operand);
        e = call;
        return;
    }
    if (e->op == ExprOp::Construct && isOptional(original) && e->operands.empty()) {
        auto it = m_optionals.find(original->element);
        if (it == m_optionals.end() || !it->second.valid) return;
        for (uint32_t i = 0; i < 1 + it->second.words; ++i) e->operands.push_back(uintConst(0, e->loc));
        return;
    }
    if (e->op == ExprOp::Intrinsic && e->name == "$as" && valueType && valueType->kind == TypeKind::Interface &&
        isOptional(original)) {
        auto it = m_optionals.find(original->element);
        if (it == m_optionals.end() || !it->second.valid) return;
        Existential& x = m_existentials[valueType];
        Conformer* c = x.find(e->subject);
        if (!c) {  // no value of T is ever boxed in this interface: always none
            ir::Expr* zero = expr(ExprOp::Construct, it->second.rep, e->loc);
            for (uint32_t i = 0; i < 1 + it->second.words; ++i) zero->operands.push_back(uintConst(0, e->loc));
            e = zero;
            return;
        }
        ir::Expr* call = expr(ExprOp::Call, it->second.rep, e->loc);
        call->callee = asFunction(x, *c, it->second);
        call->operands.push_back(e->operands[0]);
        e = call;
        return;
    }
    if (e->op == ExprOp::Construct && original && original->kind == TypeKind::Interface && e->operands.empty()) {
        // A default-initialized interface-typed value: every word zero.
        const Existential& x = m_existentials[original];
        for (uint32_t i = 0; i < 1 + x.words; ++i) e->operands.push_back(uintConst(0, e->loc));
        return;
    }
    if (ir::Expr* lowered = lowerOptionalOp(e, valueType, rhsType)) {
        e = lowered;
        return;
    }
    if (e->op == ExprOp::Intrinsic && e->name == "$is" && valueType && valueType->kind == TypeKind::Interface) {
        // `v is T`: v's ID is T's among the interface's conformances (false when no T is ever boxed in one).
        Existential& x = m_existentials[valueType];
        Conformer* c = x.find(e->subject);
        ir::Expr* test = expr(ExprOp::Binary, m_types.boolType(), e->loc);
        test->binaryOp = BinaryOp::Equal;
        test->operands = {indexed(e->operands[0], m_types.uintType(), 0), uintConst(c ? c->id : uint32_t(x.conformers.size()), e->loc)};
        e = test;
        return;
    }
    if (e->op == ExprOp::WitnessCall && e->subject && e->subject->kind == TypeKind::Interface) {
        Existential& x = m_existentials[e->subject];
        auto* req = e->decl ? e->decl->as<CallableDecl>() : nullptr;
        std::string why;
        if (!req) why = "it is not a method";
        else if (req->modifiers.has(ModifierKind::Static) || req->is<ConstructorDecl>()) why = "it is static";
        else if (req->generics || !e->genericArgs.empty()) why = "it is generic";
        else if (req->checked) {
            for (Type* p : req->checked->paramTypes)
                if (mentionsAbstractType(p)) why = "its parameters use 'This' or an associated type";
            if (mentionsAbstractType(req->checked->type)) why = "its result uses 'This' or an associated type";
        }
        if (!why.empty()) {
            m_diagnostics.report(DiagCode::ExistentialRequirement, SourceSpan{e->loc, 1},
                                 "requirement " + quoted(req ? std::string(req->name.text()) : std::string("?")) + " of " +
                                     quoted(ast::typeName(e->subject)) + " cannot be called on an interface-typed value: " + why);
            return;
        }
        ir::Function* f = dispatcher(x, e);
        ir::Expr* call = expr(ExprOp::Call, e->type, e->loc);
        call->callee = f;
        call->operands = e->operands;
        e = call;
    }
}

ir::Expr* ExistentialLowering::lowerOptionalOp(ir::Expr* e, Type* valueType, Type* rhsType) {
    auto optionalOf = [&](Type* t) -> OptionalRep* {
        if (!isOptional(t)) return nullptr;
        auto it = m_optionals.find(t->element);
        return it != m_optionals.end() && it->second.valid ? &it->second : nullptr;
    };
    auto hasValue = [&](ir::Expr* optional, bool negate) {
        ir::Expr* test = expr(ExprOp::Binary, m_types.boolType(), e->loc);
        test->binaryOp = negate ? BinaryOp::Equal : BinaryOp::NotEqual;
        test->operands = {indexed(optional, m_types.uintType(), 0), uintConst(0, e->loc)};
        return test;
    };
    Type* original = e->type;  // already mapped for e itself; its Optional-ness is read from the operands
    if (e->op == ExprOp::Intrinsic && e->name == "$optional.hasValue" && e->operands.size() == 1) return hasValue(e->operands[0], false);
    if (e->op == ExprOp::Intrinsic && e->name == "$optional.value" && e->operands.size() == 1) {
        OptionalRep* o = optionalOf(valueType);
        if (!o) return nullptr;
        ir::Expr* call = expr(ExprOp::Call, o->element, e->loc);
        call->callee = optionalValue(*o);
        call->operands.push_back(e->operands[0]);
        return call;
    }
    if (e->op == ExprOp::Binary && (e->binaryOp == BinaryOp::Equal || e->binaryOp == BinaryOp::NotEqual) &&
        (isOptional(valueType) || isOptional(rhsType))) {
        // `o == none` / `o != none` (the checker allows nothing else): a test of o's hasValue word.
        const bool lhsNone = valueType && valueType->element && valueType->element->kind == TypeKind::Void;
        const bool rhsNone = rhsType && rhsType->element && rhsType->element->kind == TypeKind::Void;
        if (lhsNone && rhsNone) {
            ir::Expr* c = expr(ExprOp::ConstInt, m_types.boolType(), e->loc);
            c->intValue = e->binaryOp == BinaryOp::Equal;
            return c;
        }
        return hasValue(lhsNone ? e->operands[1] : e->operands[0], e->binaryOp == BinaryOp::Equal);
    }
    (void)original;
    return nullptr;
}

void ExistentialLowering::rewriteStmt(ir::Stmt* s) {
    if (!s) return;
    rewrite(s->expr);
    rewrite(s->step);
    rewriteStmt(s->init);
    rewriteStmt(s->body);
    rewriteStmt(s->elseBody);
    for (ir::Stmt* c : s->children) rewriteStmt(c);
}

void ExistentialLowering::run() {
    for (ir::Function* f : m_module.functions) {
        for (const ir::Param& p : f->params)
            if (p.type && p.type->kind == TypeKind::Interface && !p.isUniform) existentialOf(p.type);
        if (f->result && f->result->kind == TypeKind::Interface) existentialOf(f->result);
        for (const ir::Param& p : f->params) noteType(p.type, f->decl ? f->decl->span.begin : SourceLoc{});
        noteType(f->result, f->decl ? f->decl->span.begin : SourceLoc{});
        for (const ir::Local* l : f->locals) noteType(l->type, l->decl ? l->decl->span.begin : SourceLoc{});
        collectStmt(f->body);
    }
    for (ir::Global* g : m_module.globals) collect(g->init);
    for (ir::StructDef* s : m_module.structs)
        for (ir::Field& f : s->fields) noteType(f.type, f.decl ? f.decl->span.begin : SourceLoc{});
    if (m_existentials.empty() && m_optionals.empty()) return;
    for (Type* iface : m_order) {
        Existential& x = m_existentials[iface];
        for (const Conformer& c : x.conformers) x.words = std::max(x.words, c.words);
        applyAnyValueSize(x);
        x.rep = m_types.array(m_types.uintType(), IntVal::constant(1 + x.words));
    }
    m_userFunctions = m_module.functions.size();
    for (Type* iface : m_order) buildPackers(m_existentials[iface]);
    for (size_t i = 0; i < m_userFunctions; ++i) {
        ir::Function* f = m_module.functions[i];
        m_current = f;
        for (ir::Param& p : f->params)
            if (!p.isUniform) p.type = mapType(p.type);
        f->result = mapType(f->result);
        for (ir::Local* l : f->locals) l->type = mapType(l->type);
        rewriteStmt(f->body);
    }
    m_current = nullptr;
    for (ir::Global* g : m_module.globals) {
        if (g->kind == ir::GlobalKind::Uniform || g->kind == ir::GlobalKind::CBufferMember) continue;
        g->type = mapType(g->type);
        rewrite(g->init);
    }
    for (ir::StructDef* s : m_module.structs)
        for (ir::Field& f : s->fields) f.type = mapType(f.type);
}

void Lowerer::lowerExistentials() { ExistentialLowering(*this).run(); }

ir::Stmt* Lowerer::lowerIfLet(IfStmt* stmt) {
    VarDecl* var = stmt->binding;
    const SourceLoc loc = stmt->span.begin;
    ir::Stmt* block = m_module->newStmt(StmtOp::Block, loc);
    ir::Expr* init = lowerExpr(var->init);
    if (!init || !isOptionalType(init->type)) return block;  // diagnosed by the checker
    ir::Local* optional = m_module->newLocal(*m_function, "optional", init->type, nullptr);
    ir::Stmt* hold = m_module->newStmt(StmtOp::Var, loc);
    hold->local = optional;
    hold->expr = init;
    block->children.push_back(hold);
    auto read = [&](const char* name, Type* type) {
        ir::Expr* ref = m_module->newExpr(ExprOp::LocalRef, optional->type, loc);
        ref->local = optional;
        ir::Expr* e = m_module->newExpr(ExprOp::Intrinsic, type, loc);
        e->name = name;
        e->operands.push_back(ref);
        return e;
    };
    ir::Stmt* branch = m_module->newStmt(StmtOp::If, loc);
    branch->expr = read("$optional.hasValue", m_types.boolType());
    ir::Stmt* then = m_module->newStmt(StmtOp::Block, loc);
    ir::Local* bound = m_module->newLocal(*m_function, nameOf(var), typeOf(var), var);
    m_locals[var] = bound;
    ir::Stmt* bind = m_module->newStmt(StmtOp::Var, var->span.begin);
    bind->local = bound;
    bind->expr = read("$optional.value", typeOf(var));
    then->children.push_back(bind);
    then->children.push_back(lowerStmt(stmt->thenStmt));
    branch->body = then;
    if (stmt->elseStmt) branch->elseBody = lowerStmt(stmt->elseStmt);
    block->children.push_back(branch);
    return block;
}

}  // namespace facet::compiler::lower
