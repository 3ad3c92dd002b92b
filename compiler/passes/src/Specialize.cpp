#include "facet/compiler/passes/Specialize.h"

#include <functional>
#include <map>
#include <optional>

namespace facet::compiler {

namespace {

using namespace facet::compiler::ast;
using ir::ExprOp;
using ir::StmtOp;

std::string argText(const GenericArg& a) {
    if (a.type) return typeName(a.type);
    return a.value.isConst() ? std::to_string(a.value.value) : "?";
}

class Specializer {
public:
    Specializer(const ir::Module& source, SemanticChecker& checker, DiagnosticSink& diagnostics, SourceSpan at,
                Substitution globals = {})
        : m_source(source), m_checker(checker), m_types(checker.types()), m_diagnostics(diagnostics), m_at(at),
          m_globalArgs(std::move(globals)), m_out(std::make_unique<ir::Module>()) {}

    bool conforms(Type* type, const InterfaceDecl* iface) {
        if (m_checker.isBuiltinConformance(type, iface)) return true;
        Substitution subst;
        return findTable(type, iface, nullptr, subst) != nullptr;
    }

    bool run(const ir::Function& entry, const std::vector<GenericArg>& args) {
        if (args.size() != entry.generics.size()) {
            return fail("entry point '" + entry.name + "' takes " + std::to_string(entry.generics.size()) +
                        " generic arguments, " + std::to_string(args.size()) + " given");
        }
        for (size_t i = 0; i < args.size(); ++i)
            if (!checkArgument(entry.generics[i], args[i])) return false;
        ir::Function* f = specialize(entry, args, 0);
        if (!f || m_failed) return false;
        f->name = entry.name;  // the kernel keeps its entry point's name
        return true;
    }

    std::unique_ptr<ir::Module> take() { return std::move(m_out); }

private:
    bool fail(const std::string& message) {
        if (!m_failed) m_diagnostics.report(DiagCode::InternalError, m_at, message);
        m_failed = true;
        return false;
    }

    bool checkArgument(const ir::GenericParam& param, const GenericArg& arg) {
        const std::string name(param.decl->name.text());
        if (param.isValue) {
            if (arg.type || !arg.value.isConst()) return fail("generic parameter '" + name + "' needs an integer constant");
            return true;
        }
        if (!arg.type || arg.type->isError()) return fail("generic parameter '" + name + "' needs a type");
        for (const InterfaceDecl* bound : param.bounds)
            if (!conforms(arg.type, bound))
                return fail("type '" + typeName(arg.type) + "' does not conform to '" + std::string(bound->name.text()) +
                            "', the bound of generic parameter '" + name + "'");
        return true;
    }

    /// The witness table by which concrete `subject` conforms to `iface` (with `ifaceArgs` when given), and
    /// in `subst` what the table's parameters are for it. Several can apply (a struct's own conformance and a
    /// blanket extension's): as in Slang, the most specific wins: the struct's own, then a non-generic
    /// extension's, then a generic extension of the struct, then a blanket extension.
    const ir::WitnessTable* findTable(Type* subject, const InterfaceDecl* iface, const std::vector<GenericArg>* ifaceArgs,
                                      Substitution& subst) {
        const ir::WitnessTable* best = nullptr;
        const ir::WitnessTable* ambiguous = nullptr;
        int bestRank = 4;
        for (const ir::WitnessTable* table : m_source.witnessTables) {
            if (table->iface != iface) continue;
            Substitution s;
            int rank = 0;
            if (auto* sd = table->conformer->as<StructDecl>()) {
                if (subject->kind != TypeKind::Struct || subject->decl != sd) continue;
                if (sd->generics)
                    for (size_t i = 0; i < sd->generics->params.size() && i < subject->args.size(); ++i)
                        s.map.push_back({sd->generics->params[i], subject->args[i]});
            } else if (auto* ext = table->conformer->as<ExtensionDecl>()) {
                std::vector<GenericArg> args;
                if (!m_checker.matchExtension(ext, subject, args)) continue;
                const bool generic = ext->generics && !ext->generics->params.empty();
                if (generic) {
                    for (size_t i = 0; i < ext->generics->params.size() && i < args.size(); ++i)
                        s.map.push_back({ext->generics->params[i], args[i]});
                    rank = table->pattern && table->pattern->kind == TypeKind::GenericParam ? 3 : 2;
                } else {
                    rank = 1;
                    if (subject->kind == TypeKind::Struct)
                        if (auto* sd = static_cast<StructDecl*>(subject->decl); sd->generics)
                            for (size_t i = 0; i < sd->generics->params.size() && i < subject->args.size(); ++i)
                                s.map.push_back({sd->generics->params[i], subject->args[i]});
                }
            } else {
                continue;
            }
            if (ifaceArgs && !table->ifaceArgs.empty()) {
                bool same = table->ifaceArgs.size() == ifaceArgs->size();
                for (size_t i = 0; same && i < ifaceArgs->size(); ++i) {
                    const GenericArg& want = (*ifaceArgs)[i];
                    const GenericArg& have = table->ifaceArgs[i];
                    if (have.type) same = want.type && m_checker.substitute(have.type, s) == want.type;
                    else same = !want.type && substituteValue(have.value, s) == want.value;
                }
                if (!same) continue;
            }
            if (rank < bestRank) {
                best = table;
                bestRank = rank;
                subst = s;
                ambiguous = nullptr;
            } else if (rank == bestRank && table->conformer != best->conformer) {
                ambiguous = table;
            }
        }
        if (best && ambiguous) {
            // Two extensions as specific as each other give the conformance (the checker reports it, E0411,
            // where it is used): no choice would be Slang's.
            fail("type '" + typeName(subject) + "' conforms to '" + std::string(iface->name.text()) +
                 "' through two extensions, neither more specific than the other");
            return nullptr;
        }
        return best;
    }

    IntVal substituteValue(const IntVal& v, const Substitution& s) { return m_types.substituteInt(v, s); }

    /// The cache key of a (function, arguments) pair: types are hash-consed, so their addresses identify them.
    using Key = std::pair<const ir::Function*, std::vector<std::pair<const void*, int64_t>>>;

    ir::Function* specialize(const ir::Function& f, const std::vector<GenericArg>& args, uint32_t depth) {
        Key key{&f, {}};
        for (const GenericArg& a : args) key.second.push_back({a.type, a.type ? 0 : a.value.value});
        if (auto it = m_cache.find(key); it != m_cache.end()) return it->second;
        if (depth >= kMaxSpecializationDepth) {
            fail("generic specializations nest deeper than " + std::to_string(kMaxSpecializationDepth) + " (at '" +
                 f.qualifiedName + "'): is a generic function instantiating itself with growing arguments?");
            return nullptr;
        }
        Substitution subst = m_globalArgs;
        for (size_t i = 0; i < f.generics.size() && i < args.size(); ++i) {
            subst.map.push_back({f.generics[i].decl, args[i]});
            // An interface's default body: its first generic parameter is the conforming type, `This`.
            if (f.generics[i].decl->is<InterfaceDecl>()) subst.thisType = args[i].type;
        }
        ir::Function* out = m_out->newFunction();
        m_cache[key] = out;
        out->name = f.name;
        out->qualifiedName = f.qualifiedName;
        if (!args.empty()) {
            out->qualifiedName += "<";
            for (size_t i = 0; i < args.size(); ++i) out->qualifiedName += (i ? "," : "") + argText(args[i]);
            out->qualifiedName += ">";
        }
        out->decl = f.decl;
        out->owner = f.owner;
        out->isStatic = f.isStatic;
        out->isMutating = f.isMutating;
        out->stage = f.stage;
        for (int i = 0; i < 3; ++i) out->numThreads[i] = f.numThreads[i];
        out->resultSemantic = f.resultSemantic;
        out->result = type(f.result, subst);
        for (const ir::Param& p : f.params) {
            ir::Param q = p;
            q.type = type(p.type, subst);
            out->params.push_back(q);
        }
        Cloner cloner{*this, f, *out, subst, depth, {}};
        for (const ir::Local* l : f.locals) cloner.locals[l] = m_out->newLocal(*out, l->name, type(l->type, subst), l->decl);
        if (f.body) out->body = cloner.stmt(f.body);
        m_out->functions.push_back(out);  // after its callees: callee-first order, as GLSL needs
        return out;
    }

    Type* type(Type* t, const Substitution& subst) {
        if (!t) return t;
        Type* r = subst.empty() ? m_checker.normalize(t) : m_checker.substitute(t, subst);
        noteStructs(r);
        return r;
    }

    /// Registers the instances of the concrete struct types inside `t` (fields first).
    void noteStructs(Type* t, uint32_t depth = 0) {
        if (!t || depth > 64) return;
        if (t->kind == TypeKind::Array || t->kind == TypeKind::Resource) return noteStructs(t->element, depth + 1);
        if (t->kind != TypeKind::Struct || m_out->instanceOf.count(t)) return;
        auto it = m_source.structOf.find(t->decl);
        if (it == m_source.structOf.end()) return;
        const ir::StructDef& def = *it->second;
        ir::StructDef* inst = m_out->newStruct();
        m_out->instanceOf[t] = inst;  // before the fields, so a cycle (already an error) stops here
        inst->name = typeName(t);
        inst->decl = def.decl;
        inst->type = t;
        Substitution subst = m_globalArgs;
        for (size_t i = 0; i < def.generics.size() && i < t->args.size(); ++i) subst.map.push_back({def.generics[i].decl, t->args[i]});
        for (const ir::Field& field : def.fields) {
            ir::Field f = field;
            f.type = subst.empty() ? m_checker.normalize(field.type) : m_checker.substitute(field.type, subst);
            noteStructs(f.type, depth + 1);
            inst->fields.push_back(f);
        }
        m_out->structs.push_back(inst);
    }

    /// The specialized copy of global `g`; a static member of a generic struct gets one per list of the
    /// struct's arguments (`args`), its initializer and type specialized with them.
    ir::Global* global(ir::Global* g, const std::vector<GenericArg>& args = {}) {
        std::pair<const ir::Global*, std::vector<std::pair<const void*, int64_t>>> key{g, {}};
        for (const GenericArg& a : args) key.second.push_back({a.type, a.type ? 0 : a.value.value});
        if (auto it = m_globals.find(key); it != m_globals.end()) return it->second;
        Substitution subst = m_globalArgs;
        if (!args.empty())
            if (auto* owner = g->decl && g->decl->parent ? g->decl->parent->as<StructDecl>() : nullptr; owner && owner->generics)
                for (size_t i = 0; i < owner->generics->params.size() && i < args.size(); ++i)
                    subst.map.push_back({owner->generics->params[i], args[i]});
        ir::Global* copy = m_out->newGlobal();
        *copy = *g;
        copy->type = type(g->type, subst);
        if (!args.empty()) copy->name += "_" + std::to_string(++m_instancedGlobals);
        m_globals[key] = copy;
        if (g->group) {
            // A cbuffer travels whole: its layout is the layout of all its members.
            ir::UniformGroup*& group = m_groups[g->group];
            if (!group) {
                group = m_out->newGroup();
                group->name = g->group->name;
                group->decl = g->group->decl;
                m_out->groups.push_back(group);
                for (ir::Global* member : g->group->members) {
                    ir::Global* m = member == g ? copy : global(member);
                    m->group = group;
                    group->members.push_back(m);
                }
            }
            copy->group = group;
        }
        if (g->init) {
            ir::Function none;
            Cloner cloner{*this, none, none, subst, 0, {}};
            copy->init = cloner.expr(g->init);
        }
        m_out->globals.push_back(copy);
        if (args.empty()) m_out->globalOf[g->decl] = copy;
        return copy;
    }

    /// Clones one function body under a substitution.
    struct Cloner {
        Specializer& s;
        const ir::Function& from;
        ir::Function& to;
        Substitution subst;
        uint32_t depth;
        std::map<const ir::Local*, ir::Local*> locals;

        ir::Stmt* stmt(const ir::Stmt* in) {
            if (!in) return nullptr;
            ir::Expr* condition = expr(in->expr);
            if (in->op == StmtOp::If) {
                // A test of generic values (`(kFeatures & 4) != 0`) is constant once they are known: keep only
                // the branch taken, so a variant has none of the code (nor the resource uses) of the other.
                if (std::optional<int64_t> value = constantInteger(condition)) {
                    if (const ir::Stmt* taken = *value != 0 ? in->body : in->elseBody) return stmt(taken);
                    return s.m_out->newStmt(StmtOp::Block, in->loc);
                }
            }
            ir::Stmt* out = s.m_out->newStmt(in->op, in->loc);
            *out = *in;
            out->expr = condition;
            out->step = expr(in->step);
            out->init = stmt(in->init);
            out->body = stmt(in->body);
            out->elseBody = stmt(in->elseBody);
            if (in->local) out->local = locals.at(in->local);
            for (size_t i = 0; i < in->children.size(); ++i) out->children[i] = stmt(in->children[i]);
            return out;
        }

        ir::Expr* expr(const ir::Expr* in) {
            if (!in) return nullptr;
            ir::Expr* out = s.m_out->newExpr(in->op, s.type(in->type, subst), in->loc);
            *out = *in;
            out->type = s.type(in->type, subst);
            for (size_t i = 0; i < in->operands.size(); ++i) out->operands[i] = expr(in->operands[i]);
            switch (in->op) {
                case ExprOp::LocalRef: out->local = locals.at(in->local); break;
                case ExprOp::GlobalRef:
                    out->global = s.global(in->global, substituteArgs(in->genericArgs));
                    out->genericArgs.clear();
                    break;
                case ExprOp::GenericValue: {
                    const GenericArg* a = subst.find(in->decl);
                    if (!a || !a->value.isConst()) {
                        s.fail("generic value '" + std::string(in->decl->name.text()) + "' has no value in '" + from.qualifiedName + "'");
                        break;
                    }
                    out->op = ExprOp::ConstInt;
                    out->intValue = a->value.value;
                    out->decl = nullptr;
                    break;
                }
                case ExprOp::Call: {
                    std::vector<GenericArg> args = substituteArgs(in->genericArgs);
                    out->callee = s.specialize(*in->callee, args, depth + 1);
                    out->genericArgs.clear();
                    break;
                }
                case ExprOp::WitnessCall: resolveWitness(*in, *out); break;
                case ExprOp::Construct:
                    if (in->operands.empty() && in->index == ir::kDefaultOfTypeParameter && isTypeParameter(in->type))
                        defaultOf(*out);
                    break;
                case ExprOp::Binary:
                    if (out->index != 0) readComparisonAsSlang(*out);
                    if (out->op == ExprOp::Binary) checkGenericComparison(*out);
                    break;
                default: break;
            }
            return out;
        }

        static bool isTypeParameter(const Type* t) {
            return t && (t->kind == TypeKind::GenericParam || t->kind == TypeKind::Associated || t->kind == TypeKind::This);
        }

        /// The default of a type parameter (`T t;`, `T()` with T : IDefaultInitializable; ir::Module's
        /// defaultInitOf), now that T is known: zero for a builtin type, the struct's default function.
        void defaultOf(ir::Expr& e) {
            Type* t = e.type;
            if (!t) return;
            if (t->kind == TypeKind::Scalar || t->kind == TypeKind::Vector || t->kind == TypeKind::Matrix) {
                ir::Expr* zero = s.m_out->newExpr(isFloatScalar(t->scalar) ? ExprOp::ConstFloat : ExprOp::ConstInt,
                                                  s.m_types.scalar(t->scalar), e.loc);
                e.index = 0;
                if (t->kind == TypeKind::Scalar) {
                    e = *zero;
                    return;
                }
                e.op = ExprOp::Splat;
                e.operands = {zero};
                return;
            }
            if (t->kind == TypeKind::Struct) {
                auto it = s.m_source.defaultInitOf.find(t->decl);
                if (it != s.m_source.defaultInitOf.end()) {
                    e.op = ExprOp::Call;
                    e.index = 0;
                    e.callee = s.specialize(*it->second, t->args, depth + 1);
                    return;
                }
            }
            s.m_diagnostics.report(DiagCode::NotAvailableYet, SourceSpan{e.loc, 0},
                                   "the default value of a type parameter that is '" + typeName(t) + "' is not supported yet");
            s.m_failed = true;
        }

        /// `a.lessThan(b)` / `a.equals(b)` written on a generic T (Ir.h's kCompare*), now that T is known: on
        /// a vector, Slang's core module compares the first elements, or all of them (`all(a == b)`).
        void readComparisonAsSlang(ir::Expr& e) {
            const uint32_t how = e.index;
            e.index = 0;
            if (e.operands.size() != 2 || !e.operands[0]->type || e.operands[0]->type->kind != TypeKind::Vector) return;
            Type* vector = e.operands[0]->type;
            if (how == ir::kCompareAllElements) {
                ir::Expr* equal = s.m_out->newExpr(ExprOp::Binary, s.m_types.withElement(vector, ScalarKind::Bool), e.loc);
                equal->binaryOp = e.binaryOp;
                equal->operands = e.operands;
                e.op = ExprOp::Intrinsic;
                e.name = "all";
                e.operands = {equal};
                return;
            }
            for (ir::Expr*& operand : e.operands) {
                ir::Expr* first = s.m_out->newExpr(ExprOp::Index, s.m_types.scalar(vector->scalar), e.loc);
                ir::Expr* zero = s.m_out->newExpr(ExprOp::ConstInt, s.m_types.scalar(ScalarKind::Int), e.loc);
                first->operands = {operand, zero};
                operand = first;
            }
        }

        /// A comparison written on a generic `T : IComparable` gives one bool; specialized with a vector it
        /// would compare elementwise. That is diagnosed rather than given a meaning generic code did not have.
        void checkGenericComparison(const ir::Expr& e) {
            using B = ast::BinaryOp;
            const bool comparison = e.binaryOp == B::Less || e.binaryOp == B::Greater || e.binaryOp == B::LessEqual ||
                                    e.binaryOp == B::GreaterEqual || e.binaryOp == B::Equal || e.binaryOp == B::NotEqual;
            if (!comparison || !e.type || e.type->kind != TypeKind::Scalar || e.operands.empty()) return;
            const Type* operand = e.operands[0]->type;
            if (!operand || operand->kind == TypeKind::Scalar || !operand->isNumericShape()) return;
            s.m_diagnostics.report(DiagCode::NotAvailableYet, SourceSpan{e.loc, 0},
                                   "comparing '" + typeName(operand) +
                                       "' values through IComparable in generic code: a vector comparison gives a "
                                       "vector of bools, the generic code expects one bool");
            s.m_failed = true;
        }

        /// The value of an integer or bool expression made of constants, static consts and operators.
        static std::optional<int64_t> constantInteger(const ir::Expr* e, int depth = 0) {
            if (!e || depth > 64 || !e->type || e->type->kind != TypeKind::Scalar || isFloatScalar(e->type->scalar))
                return std::nullopt;
            const bool isBool = e->type->scalar == ScalarKind::Bool;
            auto operand = [&](size_t i) { return i < e->operands.size() ? constantInteger(e->operands[i], depth + 1) : std::nullopt; };
            switch (e->op) {
                case ExprOp::ConstInt: return e->intValue;
                case ExprOp::GlobalRef:
                    if (e->global && e->global->kind == ir::GlobalKind::StaticConst) return constantInteger(e->global->init, depth + 1);
                    return std::nullopt;
                case ExprOp::Convert: {
                    auto v = operand(0);
                    if (!v) return std::nullopt;
                    return isBool ? int64_t(*v != 0) : *v;
                }
                case ExprOp::Unary: {
                    auto v = operand(0);
                    if (!v) return std::nullopt;
                    switch (e->unaryOp) {
                        case ast::UnaryOp::Plus: return *v;
                        case ast::UnaryOp::Minus: return -*v;
                        case ast::UnaryOp::Not: return int64_t(*v == 0);
                        case ast::UnaryOp::BitNot: return ~*v;
                        default: return std::nullopt;
                    }
                }
                case ExprOp::Binary: {
                    auto a = operand(0), b = operand(1);
                    if (!a || !b) return std::nullopt;
                    switch (e->binaryOp) {
                        case ast::BinaryOp::Mul: return *a * *b;
                        case ast::BinaryOp::Add: return *a + *b;
                        case ast::BinaryOp::Sub: return *a - *b;
                        case ast::BinaryOp::Div: return *b != 0 ? std::optional<int64_t>(*a / *b) : std::nullopt;
                        case ast::BinaryOp::Mod: return *b != 0 ? std::optional<int64_t>(*a % *b) : std::nullopt;
                        case ast::BinaryOp::Shl: return *b >= 0 && *b < 32 ? std::optional<int64_t>(*a << *b) : std::nullopt;
                        case ast::BinaryOp::Shr: return *b >= 0 && *b < 32 ? std::optional<int64_t>(*a >> *b) : std::nullopt;
                        case ast::BinaryOp::Less: return int64_t(*a < *b);
                        case ast::BinaryOp::Greater: return int64_t(*a > *b);
                        case ast::BinaryOp::LessEqual: return int64_t(*a <= *b);
                        case ast::BinaryOp::GreaterEqual: return int64_t(*a >= *b);
                        case ast::BinaryOp::Equal: return int64_t(*a == *b);
                        case ast::BinaryOp::NotEqual: return int64_t(*a != *b);
                        case ast::BinaryOp::BitAnd: return *a & *b;
                        case ast::BinaryOp::BitXor: return *a ^ *b;
                        case ast::BinaryOp::BitOr: return *a | *b;
                        case ast::BinaryOp::LogicalAnd: return int64_t(*a != 0 && *b != 0);
                        case ast::BinaryOp::LogicalOr: return int64_t(*a != 0 || *b != 0);
                        default: return std::nullopt;
                    }
                }
                default: return std::nullopt;
            }
        }

        std::vector<GenericArg> substituteArgs(const std::vector<GenericArg>& args) {
            std::vector<GenericArg> out;
            for (const GenericArg& a : args) {
                GenericArg b = a;
                if (a.type) b.type = s.type(a.type, subst);
                else b.value = s.m_types.substituteInt(a.value, subst);
                out.push_back(b);
            }
            return out;
        }

        void resolveWitness(const ir::Expr& in, ir::Expr& out) {
            Type* subject = s.type(in.subject, subst);
            const std::string req = std::string(in.iface->name.text()) + "." + std::string(in.decl->name.text());
            if (!subject || subject->kind == TypeKind::GenericParam || subject->kind == TypeKind::Associated ||
                subject->kind == TypeKind::This || subject->isError()) {
                s.fail("the call of '" + req + "' in '" + from.qualifiedName + "' is on '" +
                       (subject ? typeName(subject) : "?") + "', which is not a concrete type after specialization");
                return;
            }
            std::vector<GenericArg> ifaceArgs = substituteArgs(in.ifaceArgs);
            Substitution tableSubst;
            const ir::WitnessTable* table = s.findTable(subject, in.iface, &ifaceArgs, tableSubst);
            auto entry = table ? table->entries.find(in.decl) : decltype(table->entries.end()){};
            if (!table || entry == table->entries.end() || (!entry->second.function && !entry->second.value)) {
                s.fail("type '" + typeName(subject) + "' has no witness for '" + req + "'");
                return;
            }
            if (const ir::Global* value = entry->second.value) {
                // `T.value` of a `static const` requirement: the conformer's constant.
                out.op = ExprOp::GlobalRef;
                out.global = s.global(const_cast<ir::Global*>(value));
                out.operands.clear();
                out.genericArgs.clear();
                out.decl = nullptr;
                out.iface = nullptr;
                out.subject = nullptr;
                out.ifaceArgs.clear();
                return;
            }
            const ir::Function& witness = *entry->second.function;
            // The witness's owner's generic arguments first (the struct's, an extension's, or This).
            std::vector<GenericArg> args;
            for (const GenericArg& a : entry->second.args) {
                GenericArg b = a;
                if (a.type) b.type = s.type(s.m_checker.substitute(a.type, tableSubst), subst);
                else b.value = s.substituteValue(a.value, tableSubst);
                args.push_back(b);
            }
            for (const GenericArg& a : substituteArgs(in.genericArgs)) args.push_back(a);
            if (args.size() != witness.generics.size()) {
                s.fail("the witness '" + witness.qualifiedName + "' of '" + req + "' takes " +
                       std::to_string(witness.generics.size()) + " generic arguments, " + std::to_string(args.size()) + " known");
                return;
            }
            out.op = ExprOp::Call;
            out.callee = s.specialize(witness, args, depth + 1);
            out.genericArgs.clear();
            out.decl = nullptr;
            out.iface = nullptr;
            out.subject = nullptr;
            out.ifaceArgs.clear();
        }
    };

    const ir::Module& m_source;
    SemanticChecker& m_checker;
    TypeContext& m_types;
    DiagnosticSink& m_diagnostics;
    SourceSpan m_at;
    Substitution m_globalArgs;  // the program's global specialization parameters -> their arguments
    std::unique_ptr<ir::Module> m_out;
    std::map<Key, ir::Function*> m_cache;
    std::map<std::pair<const ir::Global*, std::vector<std::pair<const void*, int64_t>>>, ir::Global*> m_globals;
    uint32_t m_instancedGlobals = 0;
    std::map<const ir::UniformGroup*, ir::UniformGroup*> m_groups;
    bool m_failed = false;
};

}  // namespace

Result<std::unique_ptr<ir::Module>> specializeEntryPoint(const ir::Module& module, const ir::Function& entry,
                                                         const std::vector<ast::GenericArg>& args,
                                                         SemanticChecker& checker, DiagnosticSink& diagnostics,
                                                         const ast::Substitution& globals) {
    SourceSpan at = entry.decl ? entry.decl->span : SourceSpan{};
    Specializer specializer(module, checker, diagnostics, at, globals);
    if (!specializer.run(entry, args)) return makeError("cannot specialize entry point '" + entry.name + "'");
    return specializer.take();
}

bool conformsForSpecialization(const ir::Module& module, SemanticChecker& checker, ast::Type* type,
                                const ast::InterfaceDecl* iface) {
    DiagnosticSink none;
    Specializer specializer(module, checker, none, SourceSpan{});
    return specializer.conforms(type, iface);
}

}  // namespace facet::compiler
