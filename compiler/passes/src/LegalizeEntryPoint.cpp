#include "facet/compiler/passes/LegalizeEntryPoint.h"

#include <cctype>

namespace facet::compiler::passes {

namespace {

using ast::ScalarKind;
using ast::TypeKind;
using ir::ExprOp;
using ir::StmtOp;

std::string upper(std::string text) {
    for (char& c : text) c = char(std::toupper(static_cast<unsigned char>(c)));
    return text;
}

/// SV_Target3 -> ("SV_TARGET", 3); TEXCOORD -> ("TEXCOORD", -1).
std::pair<std::string, int> splitSemantic(const std::string& semantic) {
    std::string name = upper(semantic);
    size_t digits = name.size();
    while (digits > 0 && std::isdigit(static_cast<unsigned char>(name[digits - 1]))) --digits;
    if (digits == name.size()) return {name, -1};
    return {name.substr(0, digits), std::stoi(name.substr(digits))};
}

struct Builtin {
    const char* name;
    ScalarKind scalar;
    uint32_t size;
};

class EntryLegalizer {
public:
    EntryLegalizer(ir::Module& module, ir::Function& entry, TypeSource& types, const EntryPointOptions& options,
                   EntryInterface& out, DiagnosticSink& diagnostics)
        : m_module(module),
          m_entry(entry),
          m_types(types),
          m_options(options),
          m_out(out),
          m_diagnostics(diagnostics) {}

    bool run() {
        const std::optional<ir::Stage> stage = m_options.stage ? m_options.stage : m_entry.stage;
        if (!stage) {
            report(m_entry.decl ? m_entry.decl->span.begin : SourceLoc{},
                   "entry point '" + m_entry.name + "' has no stage: add [shader(\"...\")] or pass -stage");
            return false;
        }
        m_stage = *stage;
        ir::Function* main = m_module.newFunction();
        main->name = main->qualifiedName = "main";
        main->result = m_types.voidType();
        main->stage = m_stage;
        for (int i = 0; i < 3; ++i) main->numThreads[i] = m_entry.numThreads[i];
        m_main = main;
        ir::Stmt* body = m_module.newStmt(StmtOp::Block, SourceLoc{});
        main->body = body;
        m_body = body;

        std::vector<ir::Local*> locals;
        for (const ir::Param& p : m_entry.params) {
            ir::Local* l = m_module.newLocal(*main, p.name, p.type, p.decl);
            locals.push_back(l);
            ir::Stmt* var = m_module.newStmt(StmtOp::Var, SourceLoc{});
            var->local = l;
            body->children.push_back(var);
            if (p.direction == ir::ParamDirection::Out) continue;
            if (p.type->kind == TypeKind::Struct) {
                read(p.type, p.semantic.name, p.interpolation, localRef(l), p.name, true);
                continue;
            }
            const Builtin* builtin = nullptr;  // a single varying initialises its local directly
            if (ir::Global* g = varying(p.type, p.semantic.name, p.interpolation, p.name, true, builtin))
                var->expr = convert(globalRef(g), p.type);
        }
        ir::Expr* call = m_module.newExpr(ExprOp::Call, m_entry.result, SourceLoc{});
        call->callee = &m_entry;
        for (ir::Local* l : locals) call->operands.push_back(localRef(l));
        ir::Local* result = nullptr;
        if (m_entry.result && m_entry.result->kind != TypeKind::Void) {
            result = m_module.newLocal(*main, "result", m_entry.result, nullptr);
            ir::Stmt* var = m_module.newStmt(StmtOp::Var, SourceLoc{});
            var->local = result;
            var->expr = call;
            body->children.push_back(var);
        } else {
            eval(call);
        }
        for (size_t i = 0; i < m_entry.params.size(); ++i) {
            const ir::Param& p = m_entry.params[i];
            if (p.direction != ir::ParamDirection::In)
                write(p.type, p.semantic.name, p.interpolation, localRef(locals[i]), p.name, true);
        }
        if (result)
            write(result->type, m_entry.resultSemantic.name, ir::Interpolation::Default, localRef(result), "", true);
        m_module.functions.push_back(main);
        m_out.main = main;
        return !m_failed;
    }

private:
    void report(SourceLoc at, const std::string& message) {
        m_diagnostics.report(DiagCode::NotAvailableYet, SourceSpan{at, 0}, message);
        m_failed = true;
    }
    SourceLoc where() const { return m_entry.decl ? m_entry.decl->span.begin : SourceLoc{}; }

    ir::Expr* localRef(ir::Local* l) {
        ir::Expr* e = m_module.newExpr(ExprOp::LocalRef, l->type, SourceLoc{});
        e->local = l;
        return e;
    }
    ir::Expr* globalRef(ir::Global* g) {
        ir::Expr* e = m_module.newExpr(ExprOp::GlobalRef, g->type, SourceLoc{});
        e->global = g;
        return e;
    }
    void eval(ir::Expr* e) {
        ir::Stmt* s = m_module.newStmt(StmtOp::Eval, SourceLoc{});
        s->expr = e;
        m_body->children.push_back(s);
    }
    void assign(ir::Expr* to, ir::Expr* value) {
        ir::Expr* a = m_module.newExpr(ExprOp::Assign, to->type, SourceLoc{});
        a->operands = {to, value};
        eval(a);
    }

    /// `e` as type `to`: the leading components of a longer vector, then an element conversion.
    ir::Expr* convert(ir::Expr* e, ir::Type* to) {
        if (e->type == to) return e;
        ir::Type* from = e->type;
        if (from->kind == TypeKind::Vector &&
            (to->kind == TypeKind::Scalar || (to->kind == TypeKind::Vector && to->cols < from->cols))) {
            const uint32_t n = to->kind == TypeKind::Scalar ? 1 : to->cols;
            ir::Expr* s = m_module.newExpr(ExprOp::Swizzle, m_types.vector(from->scalar, n), e->loc);
            s->index = n;
            for (uint32_t i = 0; i < n; ++i) s->swizzle[i] = uint8_t(i);
            s->operands.push_back(e);
            e = s;
            if (e->type == to) return e;
        }
        ir::Expr* c = m_module.newExpr(ExprOp::Convert, to, e->loc);
        c->operands.push_back(e);
        return c;
    }

    const Builtin* builtinFor(const std::string& semantic, bool input) {
        static const Builtin kPosition{"gl_Position", ScalarKind::Float, 4},
            kFragCoord{"gl_FragCoord", ScalarKind::Float, 4}, kDepth{"gl_FragDepth", ScalarKind::Float, 1},
            kGlobalId{"gl_GlobalInvocationID", ScalarKind::UInt, 3},
            kLocalId{"gl_LocalInvocationID", ScalarKind::UInt, 3}, kGroupId{"gl_WorkGroupID", ScalarKind::UInt, 3},
            kLocalIndex{"gl_LocalInvocationIndex", ScalarKind::UInt, 1},
            kVertexIndex{"gl_VertexIndex", ScalarKind::Int, 1}, kVertexId{"gl_VertexID", ScalarKind::Int, 1},
            kInstanceIndex{"gl_InstanceIndex", ScalarKind::Int, 1}, kInstanceId{"gl_InstanceID", ScalarKind::Int, 1},
            kFrontFacing{"gl_FrontFacing", ScalarKind::Bool, 1};
        const bool vs = m_stage == ir::Stage::Vertex, fs = m_stage == ir::Stage::Fragment,
                   cs = m_stage == ir::Stage::Compute;
        if (semantic == "SV_POSITION") return vs && !input ? &kPosition : fs && input ? &kFragCoord : nullptr;
        if (semantic == "SV_DEPTH") return fs && !input ? &kDepth : nullptr;
        if (semantic == "SV_DISPATCHTHREADID") return cs && input ? &kGlobalId : nullptr;
        if (semantic == "SV_GROUPTHREADID") return cs && input ? &kLocalId : nullptr;
        if (semantic == "SV_GROUPID") return cs && input ? &kGroupId : nullptr;
        if (semantic == "SV_GROUPINDEX") return cs && input ? &kLocalIndex : nullptr;
        if (semantic == "SV_VERTEXID") return vs && input ? (m_options.vulkan ? &kVertexIndex : &kVertexId) : nullptr;
        if (semantic == "SV_INSTANCEID")
            return vs && input ? (m_options.vulkan ? &kInstanceIndex : &kInstanceId) : nullptr;
        if (semantic == "SV_ISFRONTFACE") return fs && input ? &kFrontFacing : nullptr;
        return nullptr;
    }

    ir::Global* builtinGlobal(const Builtin& b, bool input) {
        for (const InterfaceVariable& v : m_out.variables)
            if (v.isBuiltin && v.global->name == b.name) return v.global;
        ir::Global* g = m_module.newGlobal();
        g->name = b.name;
        g->type = m_types.vector(b.scalar, b.size);
        g->kind = ir::GlobalKind::Static;
        m_module.globals.push_back(g);
        InterfaceVariable v;
        v.global = g;
        v.isInput = input;
        v.isBuiltin = true;
        m_out.variables.push_back(v);
        return g;
    }

    static uint32_t locationsOf(const ir::Type* t) {
        if (t->kind == TypeKind::Matrix) return t->rows;
        if (t->kind == TypeKind::Array && t->count.isConst()) return uint32_t(t->count.value) * locationsOf(t->element);
        return 1;
    }

    static bool holdsBool(const ir::Type* t) {
        if (t->kind == TypeKind::Array) return holdsBool(t->element);
        return (t->kind == TypeKind::Scalar || t->kind == TypeKind::Vector) && t->scalar == ScalarKind::Bool;
    }

    /// The global one leaf varying goes through (a builtin or a located in/out), null after an error.
    ir::Global* varying(ir::Type* type, const std::string& semantic, ir::Interpolation interpolation,
                        const std::string& name, bool input, const Builtin*& builtin) {
        auto [base, index] = splitSemantic(semantic);
        builtin = nullptr;
        if (base.rfind("SV_", 0) == 0 && base != "SV_TARGET") {
            builtin = builtinFor(base, input);
            if (!builtin) {
                report(where(), "the semantic '" + semantic + "' is not supported as a " +
                                    std::string(shaderStageName(m_stage)) + (input ? " input" : " output") +
                                    " by the GLSL targets yet");
                return nullptr;
            }
            return builtinGlobal(*builtin, input);
        }
        if (holdsBool(type)) {
            report(where(), "the varying '" + name + "' is a bool, which GLSL stage interfaces cannot hold");
            return nullptr;
        }
        if (type->kind == TypeKind::Struct || type->kind == TypeKind::Resource) {
            report(where(), "the varying '" + name + "' of type " + ast::typeName(type) + " is not supported yet");
            return nullptr;
        }
        if (m_stage == ir::Stage::Compute) {
            report(where(), "compute entry point input '" + name + "' needs a system-value semantic");
            return nullptr;
        }
        ir::Global* g = m_module.newGlobal();
        g->name = std::string(input ? "in_" : "out_") + (name.empty() ? "value" : name);
        g->type = type;
        g->kind = ir::GlobalKind::Static;
        m_module.globals.push_back(g);
        InterfaceVariable v;
        v.global = g;
        v.isInput = input;
        v.interpolation = interpolation;
        uint32_t& next = input ? m_nextInput : m_nextOutput;
        if (base == "SV_TARGET") {
            v.location = index < 0 ? 0 : uint32_t(index);
        } else {
            v.location = next;
            next += locationsOf(type);
        }
        m_out.variables.push_back(v);
        return g;
    }

    static std::string joinName(const std::string& path, const std::string& field) {
        return path.empty() ? field : path + "_" + field;
    }
    static std::string leafName(const std::string& path, const std::string& semantic) {
        if (!path.empty()) return path;
        std::string s = semantic;
        for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
        return s.rfind("sv_", 0) == 0 ? s.substr(3) : s;
    }

    template <class Leaf>
    void flatten(ir::Type* type, const std::string& semantic, ir::Interpolation interpolation, ir::Expr* at,
                 const std::string& path, bool root, Leaf&& leaf) {
        if (type->kind == TypeKind::Struct) {
            const ir::StructDef* def = structOf(m_module, type);
            if (!def) {
                report(where(), "the varying struct " + ast::typeName(type) + " has no fields");
                return;
            }
            for (uint32_t i = 0; i < def->fields.size(); ++i) {
                const ir::Field& f = def->fields[i];
                ir::Expr* field = m_module.newExpr(ExprOp::Field, f.type, SourceLoc{});
                field->index = i;
                field->name = f.name;
                field->operands.push_back(IrCloner(m_module).expr(at));
                flatten(f.type, f.semantic.empty() ? semantic : f.semantic.name, f.interpolation, field,
                        root ? f.name : joinName(path, f.name), false, leaf);
            }
            return;
        }
        leaf(type, semantic, interpolation, at, leafName(path, semantic));
    }

    void read(ir::Type* type, const std::string& semantic, ir::Interpolation interpolation, ir::Expr* target,
              const std::string& name, bool root) {
        flatten(type, semantic, interpolation, target, type->kind == TypeKind::Struct ? "" : name, root,
                [&](ir::Type* t, const std::string& sem, ir::Interpolation interp, ir::Expr* at,
                    const std::string& leafName) {
                    const Builtin* builtin = nullptr;
                    ir::Global* g = varying(t, sem, interp, leafName, true, builtin);
                    if (g) assign(at, convert(globalRef(g), t));
                });
    }

    void write(ir::Type* type, const std::string& semantic, ir::Interpolation interpolation, ir::Expr* source,
               const std::string& name, bool root) {
        flatten(type, semantic, interpolation, source, type->kind == TypeKind::Struct ? "" : name, root,
                [&](ir::Type* t, const std::string& sem, ir::Interpolation interp, ir::Expr* at,
                    const std::string& leafName) {
                    const Builtin* builtin = nullptr;
                    ir::Global* g = varying(t, sem, interp, leafName, false, builtin);
                    if (g) assign(globalRef(g), convert(at, g->type));
                });
    }

    ir::Module& m_module;
    ir::Function& m_entry;
    TypeSource& m_types;
    EntryPointOptions m_options;
    EntryInterface& m_out;
    DiagnosticSink& m_diagnostics;
    ir::Stage m_stage = ir::Stage::Compute;  // the resolved stage (set first thing in run)
    ir::Function* m_main = nullptr;
    ir::Stmt* m_body = nullptr;
    uint32_t m_nextInput = 0, m_nextOutput = 0;
    bool m_failed = false;
};

}  // namespace

const InterfaceVariable* EntryInterface::find(const ir::Global* g) const {
    for (const InterfaceVariable& v : variables)
        if (v.global == g) return &v;
    return nullptr;
}

bool legalizeEntryPoint(ir::Module& module, ir::Function& entry, TypeSource& types, const EntryPointOptions& options,
                        EntryInterface& out, DiagnosticSink& diagnostics) {
    return EntryLegalizer(module, entry, types, options, out, diagnostics).run();
}

}  // namespace facet::compiler::passes
