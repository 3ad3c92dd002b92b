#include "facet/compiler/passes/LegalizeEntryPoint.h"

#include <cctype>

#include "DistanceVaryings.h"
#include "SystemValues.h"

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

        // The distance varyings first: each one's place in the shared gl_ClipDistance / gl_CullDistance.
        for (const ir::Param& p : m_entry.params) {
            if (p.direction != ir::ParamDirection::Out) m_distances.collect(m_module, p.type, p.semantic.name, true);
            if (p.direction != ir::ParamDirection::In) m_distances.collect(m_module, p.type, p.semantic.name, false);
        }
        if (m_entry.result) m_distances.collect(m_module, m_entry.result, m_entry.resultSemantic.name, false);

        std::vector<ir::Local*> locals;
        for (const ir::Param& p : m_entry.params) {
            ir::Local* l = m_module.newLocal(*main, p.name, p.type, p.decl);
            locals.push_back(l);
            ir::Stmt* var = m_module.newStmt(StmtOp::Var, SourceLoc{});
            var->local = l;
            body->children.push_back(var);
            if (p.direction == ir::ParamDirection::Out) continue;
            m_leafDecl = p.decl;
            if (p.type->kind == TypeKind::Struct) {
                read(p.type, p.semantic.name, p.interpolation, localRef(l), p.name, true);
                continue;
            }
            // A single varying initialises its local directly.
            if (ir::Expr* v = inputValue(p.type, p.semantic.name, p.interpolation, p.name)) var->expr = convert(v, p.type);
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
            m_leafDecl = p.decl;
            if (p.direction != ir::ParamDirection::In)
                write(p.type, p.semantic.name, p.interpolation, localRef(locals[i]), p.name, true);
        }
        m_leafDecl = nullptr;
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

    /// The builtin global `name` of the interface (one per name), declared with `redeclaration` when set.
    ir::Global* builtinGlobal(const std::string& name, ir::Type* type, bool input, const SystemValue& sv,
                              const std::string& redeclaration) {
        for (InterfaceVariable& v : m_out.variables)
            if (v.isBuiltin && v.global->name == name) return v.global;
        ir::Global* g = m_module.newGlobal();
        g->name = name;
        g->type = type;
        g->kind = ir::GlobalKind::Static;
        m_module.globals.push_back(g);
        InterfaceVariable v;
        v.global = g;
        v.isInput = input;
        v.isBuiltin = true;
        if (sv.extension) v.extension = sv.extension;
        v.redeclaration = redeclaration;
        m_out.variables.push_back(v);
        return g;
    }

    ir::Expr* element(ir::Expr* array, uint32_t i, ir::Type* type) {
        ir::Expr* e = m_module.newExpr(ExprOp::Index, type, SourceLoc{});
        ir::Expr* index = m_module.newExpr(ExprOp::ConstInt, m_types.intType(), SourceLoc{});
        index->intValue = i;
        e->operands = {array, index};
        return e;
    }

    /// Component `i` of a scalar, vector or array value (`type` is the varying's type).
    ir::Expr* component(ir::Expr* value, ir::Type* type, uint32_t i) {
        if (type->kind == TypeKind::Array) return element(value, i, type->element);
        if (type->kind != TypeKind::Vector) return value;
        ir::Expr* s = m_module.newExpr(ExprOp::Swizzle, m_types.scalar(type->scalar), SourceLoc{});
        s->index = 1;
        s->swizzle[0] = uint8_t(i);
        s->operands.push_back(value);
        return s;
    }

    /// gl_ClipDistance / gl_CullDistance hold floats: a varying of 1-8 of them (a float, a vector, an array),
    /// at `first` of the array all the entry's varyings of the semantic share (`total` elements).
    bool distancePlace(const std::string& semantic, int index, ir::Type* type, bool input, uint32_t& count,
                       uint32_t& first, uint32_t& total) {
        count = distanceComponents(type);
        if (count == 0 || count > 8) {
            report(where(), "the semantic '" + semantic + "' needs a float, a float vector or an array of floats");
            return false;
        }
        const std::string base = splitSemantic(semantic).first;
        if (m_distances.duplicated(base, index, input)) {
            report(where(), "the semantic '" + semantic + "' is given to two " + (input ? "inputs" : "outputs"));
            return false;
        }
        first = m_distances.offset(base, index, input);
        total = m_distances.total(base, input);
        if (total > 8) {
            report(where(), "the " + std::string(base == "SV_CLIPDISTANCE" ? "clip" : "cull") +
                                " distances of the entry point take " + std::to_string(total) + " floats (at most 8)");
            return false;
        }
        return true;
    }

    /// The value of an SV_ input, or null after an error.
    ir::Expr* systemValueRead(const SystemValue& sv, const std::string& semantic, int index, ir::Type* type) {
        if (sv.distances) {
            uint32_t n = 0, first = 0, total = 0;
            if (!distancePlace(semantic, index, type, true, n, first, total)) return nullptr;
            ir::Type* array = m_types.array(m_types.scalar(ScalarKind::Float), total);
            ir::Global* g = builtinGlobal(sv.name, array, true, sv,
                                          std::string("in float ") + sv.name + "[" + std::to_string(total) + "];");
            if (type->kind == TypeKind::Scalar) return element(globalRef(g), first, type);
            ir::Expr* c = m_module.newExpr(ExprOp::Construct, type, SourceLoc{});
            for (uint32_t i = 0; i < n; ++i)
                c->operands.push_back(element(globalRef(g), first + i, m_types.scalar(ScalarKind::Float)));
            return c;
        }
        ir::Type* builtinType = m_types.vector(sv.scalar, sv.size);
        if (sv.firstElement) {
            ir::Global* g = builtinGlobal(sv.name, m_types.array(builtinType, 1), true, sv, "");
            return element(globalRef(g), 0, builtinType);
        }
        ir::Expr* value = globalRef(builtinGlobal(sv.name, builtinType, true, sv, ""));
        if (sv.minus) {
            ir::Expr* d = m_module.newExpr(ExprOp::Binary, builtinType, SourceLoc{});
            d->binaryOp = ast::BinaryOp::Sub;
            d->operands = {value, globalRef(builtinGlobal(sv.minus, builtinType, true, sv, ""))};
            value = d;
        }
        return value;
    }

    void systemValueWrite(const SystemValue& sv, const std::string& semantic, int index, ir::Type* type,
                          ir::Expr* value) {
        if (sv.distances) {
            uint32_t n = 0, first = 0, total = 0;
            if (!distancePlace(semantic, index, type, false, n, first, total)) return;
            ir::Type* array = m_types.array(m_types.scalar(ScalarKind::Float), total);
            ir::Global* g = builtinGlobal(sv.name, array, false, sv,
                                          std::string("out float ") + sv.name + "[" + std::to_string(total) + "];");
            for (uint32_t i = 0; i < n; ++i)
                assign(element(globalRef(g), first + i, m_types.scalar(ScalarKind::Float)),
                       i == 0 ? component(value, type, 0) : component(IrCloner(m_module).expr(value), type, i));
            return;
        }
        ir::Type* builtinType = m_types.vector(sv.scalar, sv.size);
        if (sv.firstElement) {
            ir::Global* g = builtinGlobal(sv.name, m_types.array(builtinType, 1), false, sv, "");
            assign(element(globalRef(g), 0, builtinType), convert(value, builtinType));
            return;
        }
        ir::Global* g = builtinGlobal(sv.name, builtinType, false, sv, sv.redeclaration ? sv.redeclaration : "");
        assign(globalRef(g), convert(value, builtinType));
    }

    /// The integer argument of `[[vk::NAME(n)]]` on a declaration (also what `layout(NAME = n)` becomes), or
    /// -1 when it has none; an argument that is not an integer literal is reported.
    int64_t intAttribute(const ast::Decl& decl, std::string_view name) {
        for (const ast::Attribute* a : decl.attributes) {
            if (a->scope.text() != "vk" || a->name.text() != name) continue;
            const ast::IntLiteralExpr* literal = a->args.size() == 1 ? a->args[0]->as<ast::IntLiteralExpr>() : nullptr;
            if (!literal) {
                report(a->span.begin, "vk::" + std::string(name) + " needs one integer literal");
                return -1;
            }
            return int64_t(literal->value);
        }
        return -1;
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

    /// An SV_ semantic's builtin (null, reported, when the target or stage has none).
    const SystemValue* systemValue(const std::string& semantic, const std::string& base, bool input) {
        std::string why;
        const SystemValue* sv = findSystemValue(base, m_stage, input, m_options.vulkan, why);
        if (!sv)
            report(where(), "the semantic '" + semantic + "' is not supported as a " +
                                std::string(shaderStageName(m_stage)) + (input ? " input" : " output") +
                                (why.empty() ? " by the GLSL targets yet" : ": " + why));
        return sv;
    }

    static bool isSystemSemantic(const std::string& base) { return base.rfind("SV_", 0) == 0 && base != "SV_TARGET"; }

    /// The value of one leaf input (a builtin's, or a located `in` global's), null after an error.
    ir::Expr* inputValue(ir::Type* type, const std::string& semantic, ir::Interpolation interpolation,
                         const std::string& name) {
        auto [base, index] = splitSemantic(semantic);
        if (isSystemSemantic(base)) {
            const SystemValue* sv = systemValue(semantic, base, true);
            return sv ? systemValueRead(*sv, semantic, index, type) : nullptr;
        }
        ir::Global* g = userVarying(type, base, index, interpolation, name, true);
        return g ? globalRef(g) : nullptr;
    }

    /// Stores one leaf output.
    void storeOutput(ir::Type* type, const std::string& semantic, ir::Interpolation interpolation,
                     const std::string& name, ir::Expr* value) {
        auto [base, index] = splitSemantic(semantic);
        if (isSystemSemantic(base)) {
            if (const SystemValue* sv = systemValue(semantic, base, false))
                systemValueWrite(*sv, semantic, index, type, value);
            return;
        }
        if (ir::Global* g = userVarying(type, base, index, interpolation, name, false))
            assign(globalRef(g), convert(value, g->type));
    }

    /// A located `in` or `out` global for a user varying, null after an error.
    ir::Global* userVarying(ir::Type* type, const std::string& base, int index, ir::Interpolation interpolation,
                            const std::string& name, bool input) {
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
        int64_t explicitLocation = -1, blendIndex = -1;
        if (m_leafDecl) {
            explicitLocation = intAttribute(*m_leafDecl, "location");
            blendIndex = intAttribute(*m_leafDecl, "index");
        }
        if (explicitLocation >= 0) {  // `[[vk::location(n)]]` / `layout(location = n)`
            v.location = uint32_t(explicitLocation);
        } else if (base == "SV_TARGET") {
            v.location = index < 0 ? 0 : uint32_t(index);
        } else {
            v.location = next;
            next += locationsOf(type);
        }
        if (blendIndex >= 0) {  // `[[vk::index(1)]]`: the second source of dual-source blending
            if (m_stage != ir::Stage::Fragment || input || blendIndex > 1) {
                report(where(), "vk::index on '" + name + "': it is only for fragment outputs, 0 or 1");
                return nullptr;
            }
            v.blendIndex = int32_t(blendIndex);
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
                const ast::Decl* outer = m_leafDecl;
                m_leafDecl = f.decl;
                flatten(f.type, f.semantic.empty() ? semantic : f.semantic.name, f.interpolation, field,
                        root ? f.name : joinName(path, f.name), false, leaf);
                m_leafDecl = outer;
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
                    if (ir::Expr* v = inputValue(t, sem, interp, leafName)) assign(at, convert(v, t));
                });
    }

    void write(ir::Type* type, const std::string& semantic, ir::Interpolation interpolation, ir::Expr* source,
               const std::string& name, bool root) {
        flatten(type, semantic, interpolation, source, type->kind == TypeKind::Struct ? "" : name, root,
                [&](ir::Type* t, const std::string& sem, ir::Interpolation interp, ir::Expr* at,
                    const std::string& leafName) {
                    storeOutput(t, sem, interp, leafName, at);
                });
    }

    ir::Module& m_module;
    ir::Function& m_entry;
    TypeSource& m_types;
    EntryPointOptions m_options;
    EntryInterface& m_out;
    DiagnosticSink& m_diagnostics;
    ir::Stage m_stage = ir::Stage::Compute;  // the resolved stage (set first thing in run)
    const ast::Decl* m_leafDecl = nullptr;  // the parameter or field of the varying being made (its attributes)
    DistanceVaryings m_distances;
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
