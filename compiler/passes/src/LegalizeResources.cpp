#include "facet/compiler/passes/LegalizeResources.h"

#include <deque>
#include <set>

#include "facet/compiler/passes/IrUtil.h"

namespace facet::compiler::passes {

namespace {

using ast::ResourceKind;
using ast::TypeKind;
using ir::ExprOp;
using ir::StmtOp;

std::string join(const std::string& path, std::string_view name) {
    return path.empty() ? std::string(name) : path + "." + std::string(name);
}

std::string underscored(std::string text) {
    for (char& c : text)
        if (c == '.' || c == '$') c = '_';
    return text;
}

/// Where a value that holds resources lives: a slot path in a program block, the array indices taken on the
/// way (outermost first) and, when the value holds data, the expression that reads that data.
struct Path {
    struct Dim {
        uint32_t count = 0;
        ir::Expr* index = nullptr;
    };
    std::string block;
    std::string slot;
    std::vector<Dim> dims;
    ir::Expr* data = nullptr;
    bool poisoned = false;  // the path of a local whose initializer was an error: uses report nothing more
};

/// What one function body is rewritten under.
struct FunctionState {
    ir::Function* function = nullptr;
    std::map<uint32_t, Path> bound;            // old parameter index -> the resource path it stands for
    std::map<uint32_t, ir::Global*> asGlobal;  // the entry point's uniform parameters, now globals
    std::vector<int> newIndex;                 // old parameter index -> new (-1: dropped)
    std::map<const ir::Local*, Path> aliases;  // locals initialised with a resource path
};

class Legalizer {
public:
    Legalizer(ir::Module& module, TypeSource& types, ResourceLegalization& out, DiagnosticSink& diagnostics)
        : m_module(module), m_types(types), m_out(out), m_diagnostics(diagnostics) {}

    bool run(ir::Function& entry) {
        FunctionState state;
        state.function = &entry;
        std::vector<ir::Param> kept;
        for (uint32_t i = 0; i < entry.params.size(); ++i) {
            const ir::Param& p = entry.params[i];
            if (!p.isUniform) {
                state.newIndex.push_back(int(kept.size()));
                kept.push_back(p);
                continue;
            }
            ir::Global* g = m_module.newGlobal();
            g->name = p.name;
            g->type = p.type;
            g->kind = ir::GlobalKind::Uniform;
            m_module.globals.push_back(g);
            state.asGlobal[i] = g;
            state.newIndex.push_back(-1);
        }
        entry.params = std::move(kept);
        m_processed.insert(&entry);
        m_queue.push_back(std::move(state));
        while (!m_queue.empty()) {
            FunctionState s = std::move(m_queue.front());
            m_queue.pop_front();
            if (s.function->body) stmt(s.function->body, s);
            std::vector<ir::Local*> locals;
            for (ir::Local* l : s.function->locals)
                if (!s.aliases.count(l)) locals.push_back(l);
            s.function->locals = std::move(locals);
        }
        pruneStructs();
        return !m_failed;
    }

private:
    // ---- diagnostics and small builders --------------------------------------------------------
    void unsupported(const ir::Expr& at, const std::string& what) {
        m_diagnostics.report(DiagCode::NotAvailableYet, SourceSpan{at.loc, 0},
                             "the GLSL targets do not support " + what + " yet");
        m_failed = true;
    }
    void internal(const ir::Expr& at, const std::string& what) {
        m_diagnostics.report(DiagCode::InternalError, SourceSpan{at.loc, 0}, "LegalizeResources: " + what);
        m_failed = true;
    }

    ir::Expr* globalRef(ir::Global* g, SourceLoc loc) {
        ir::Expr* e = m_module.newExpr(ExprOp::GlobalRef, g->type, loc);
        e->global = g;
        return e;
    }
    ir::Expr* paramRef(uint32_t index, ir::Type* type, SourceLoc loc) {
        ir::Expr* e = m_module.newExpr(ExprOp::ParamRef, type, loc);
        e->index = index;
        return e;
    }
    ir::Expr* toInt(ir::Expr* e) {
        if (e->type == m_types.intType()) return e;
        ir::Expr* c = m_module.newExpr(ExprOp::Convert, m_types.intType(), e->loc);
        c->operands.push_back(e);
        return c;
    }
    ir::Expr* binary(ast::BinaryOp op, ir::Expr* a, ir::Expr* b) {
        ir::Expr* e = m_module.newExpr(ExprOp::Binary, a->type, a->loc);
        e->binaryOp = op;
        e->operands = {a, b};
        return e;
    }
    ir::Expr* constInt(int64_t value, SourceLoc loc) {
        ir::Expr* e = m_module.newExpr(ExprOp::ConstInt, m_types.intType(), loc);
        e->intValue = value;
        return e;
    }
    Path clonePath(const Path& p) {
        IrCloner cloner(m_module);
        Path q = p;
        for (Path::Dim& d : q.dims) d.index = cloner.expr(d.index);
        q.data = cloner.expr(p.data);
        return q;
    }

    // ---- the globals the pass makes --------------------------------------------------------------
    ir::Global* makeGlobal(const std::string& name, ir::Type* type) {
        ir::Global* g = m_module.newGlobal();
        g->name = name;
        g->type = type;
        g->kind = ir::GlobalKind::Uniform;
        m_module.globals.push_back(g);
        return g;
    }

    ir::Global* resourceGlobal(const Path& p, ir::Type* leaf) {
        const std::string key = p.block + "\n" + p.slot;
        if (auto it = m_resources.find(key); it != m_resources.end()) return it->second;
        uint32_t total = 1;
        for (const Path::Dim& d : p.dims) total *= d.count;
        ir::Type* type = p.dims.empty() ? leaf : m_types.array(leaf, total);
        ir::Global* g = nullptr;
        if (p.block == kLooseBlock)  // a loose resource global is already what GLSL wants
            for (ir::Global* existing : m_module.globals)
                if (existing->name == p.slot && existing->type == type && existing->kind == ir::GlobalKind::Uniform)
                    g = existing;
        if (!g) g = makeGlobal(underscored(p.block == kLooseBlock ? p.slot : p.block + "." + p.slot), type);
        m_resources[key] = g;
        m_out.resources.push_back({g, p.block, p.slot});
        return g;
    }

    ir::Global* uniformBlockGlobal(const std::string& block, const std::string& slot, ir::Type* type) {
        const std::string key = block + "\n" + slot;
        if (auto it = m_blocks.find(key); it != m_blocks.end()) return it->second;
        std::string name = slot.empty() ? block : (block == kLooseBlock ? slot : block + "." + slot);
        ir::Global* g = makeGlobal(underscored(name), type);
        m_blocks[key] = g;
        m_out.uniformBlocks.push_back({g, block, slot});
        return g;
    }

    // ---- resource paths --------------------------------------------------------------------------
    bool isPath(const ir::Expr* e, const FunctionState& s) const {
        switch (e->op) {
            case ExprOp::GlobalRef:
                return holdsResources(m_module, e->global->type);
            case ExprOp::ParamRef:
                if (s.bound.count(e->index)) return true;
                if (auto it = s.asGlobal.find(e->index); it != s.asGlobal.end())
                    return holdsResources(m_module, it->second->type);
                return false;
            case ExprOp::LocalRef:
                return s.aliases.count(e->local) > 0;
            case ExprOp::Deref:
            case ExprOp::Field:
                return isPath(e->operands[0], s);
            case ExprOp::Index:
                return !isLeafResource(e->operands[0]->type) && isPath(e->operands[0], s);
            default:
                return false;
        }
    }

    Path rootOf(ir::Global* g, SourceLoc loc) {
        Path p;
        if (g->type->kind == TypeKind::Resource && g->type->resource == ResourceKind::ParameterBlock) {
            p.block = g->name;
            return p;
        }
        p.block = kLooseBlock;
        p.slot = g->name;
        if (holdsData(m_module, g->type)) p.data = globalRef(g, loc);
        return p;
    }

    Path resolve(ir::Expr* e, FunctionState& s) {
        switch (e->op) {
            case ExprOp::GlobalRef:
                return rootOf(e->global, e->loc);
            case ExprOp::ParamRef:
                if (auto it = s.asGlobal.find(e->index); it != s.asGlobal.end()) return rootOf(it->second, e->loc);
                return clonePath(s.bound.at(e->index));
            case ExprOp::LocalRef: {
                const Path& alias = s.aliases.at(e->local);
                if (alias.poisoned) return alias;
                return clonePath(alias);
            }
            case ExprOp::Deref: {
                Path p = resolve(e->operands[0], s);
                ir::Type* block = e->operands[0]->type;
                Path q;
                if (!p.dims.empty()) unsupported(*e, "arrays of ParameterBlock or ConstantBuffer");
                if (block->resource == ResourceKind::ParameterBlock) {
                    q.block = p.slot.empty() ? p.block : p.block + "." + p.slot;
                    if (holdsData(m_module, e->type))
                        q.data = globalRef(uniformBlockGlobal(q.block, "", e->type), e->loc);
                } else {
                    q.block = p.block;
                    q.slot = p.slot;
                    q.data = globalRef(uniformBlockGlobal(p.block, p.slot, e->type), e->loc);
                }
                return q;
            }
            case ExprOp::Field: {
                Path p = resolve(e->operands[0], s);
                p.slot = join(p.slot, e->name);
                if (p.data && holdsData(m_module, e->type)) {
                    ir::Expr* f = m_module.newExpr(ExprOp::Field, e->type, e->loc);
                    f->index = e->index;
                    f->name = e->name;
                    f->operands.push_back(p.data);
                    p.data = f;
                } else {
                    p.data = nullptr;
                }
                return p;
            }
            case ExprOp::Index: {
                Path p = resolve(e->operands[0], s);
                ir::Expr* index = expr(e->operands[1], s);
                ir::Type* array = e->operands[0]->type;
                if (!holdsResources(m_module, e->type)) {  // into plain data: a vector, a matrix, a data array
                    if (p.data) {
                        ir::Expr* ix = m_module.newExpr(ExprOp::Index, e->type, e->loc);
                        ix->operands = {p.data, index};
                        p.data = ix;
                    }
                    return p;
                }
                if (array->kind != TypeKind::Array || !array->count.isConst()) {
                    unsupported(*e, "this index into a value holding resources");
                    return p;
                }
                ir::Expr* dataIndex = index;
                if (holdsResources(m_module, e->type)) {
                    p.dims.push_back({uint32_t(array->count.value), index});
                    dataIndex = IrCloner(m_module).expr(index);
                }
                if (p.data && holdsData(m_module, e->type)) {
                    ir::Expr* ix = m_module.newExpr(ExprOp::Index, e->type, e->loc);
                    ix->operands = {p.data, dataIndex};
                    p.data = ix;
                } else {
                    p.data = nullptr;
                }
                return p;
            }
            default:
                internal(*e, "not a resource path");
                return {};
        }
    }

    ir::Expr* usePath(ir::Expr* e, Path p) {
        if (p.poisoned) return e;
        if (isLeafResource(e->type)) {
            ir::Expr* ref = globalRef(resourceGlobal(p, e->type), e->loc);
            if (p.dims.empty()) return ref;
            ir::Expr* flat = toInt(p.dims[0].index);
            for (size_t k = 1; k < p.dims.size(); ++k)
                flat = binary(ast::BinaryOp::Add, binary(ast::BinaryOp::Mul, flat, constInt(p.dims[k].count, e->loc)),
                              toInt(p.dims[k].index));
            ir::Expr* ix = m_module.newExpr(ExprOp::Index, e->type, e->loc);
            ix->operands = {ref, flat};
            return ix;
        }
        if (holdsResources(m_module, e->type)) {
            unsupported(*e, "using a value that holds resources (" + ast::typeName(e->type) +
                                ") other than through its fields, as a function argument or a local's initializer");
            return e;
        }
        if (!p.data) {
            // A struct without fields inside a block has no bytes there, so there is no value to read.
            unsupported(*e, "reading a struct without data (" + ast::typeName(e->type) + ") out of a block");
            return e;
        }
        return p.data;
    }

    // ---- rewriting -------------------------------------------------------------------------------
    ir::Expr* expr(ir::Expr* e, FunctionState& s) {
        if (!e) return e;
        if (isPath(e, s)) return usePath(e, resolve(e, s));
        switch (e->op) {
            case ExprOp::ParamRef: {
                if (auto it = s.asGlobal.find(e->index); it != s.asGlobal.end()) return globalRef(it->second, e->loc);
                if (e->index >= s.newIndex.size() || s.newIndex[e->index] < 0) {
                    internal(*e, "a reference to a dropped parameter");
                    return e;
                }
                e->index = uint32_t(s.newIndex[e->index]);
                return e;
            }
            case ExprOp::Call:
                return call(e, s);
            case ExprOp::Assign:
                if (holdsResources(m_module, e->operands[0]->type))
                    unsupported(*e, "assigning a value that holds resources");
                break;
            default:
                break;
        }
        for (ir::Expr*& o : e->operands) o = expr(o, s);
        return e;
    }

    ir::Expr* call(ir::Expr* e, FunctionState& s) {
        ir::Function* callee = e->callee;
        std::vector<std::pair<uint32_t, Path>> bindings;
        for (uint32_t i = 0; i < e->operands.size() && i < callee->params.size(); ++i) {
            if (!holdsResources(m_module, callee->params[i].type)) continue;
            if (!isPath(e->operands[i], s)) {
                unsupported(*e->operands[i],
                            "passing a value that holds resources which is not a global, a parameter "
                            "or one of their fields");
                return e;
            }
            bindings.push_back({i, resolve(e->operands[i], s)});
        }
        if (bindings.empty()) {
            for (ir::Expr*& o : e->operands) o = expr(o, s);
            if (m_processed.insert(callee).second) {
                FunctionState plain;
                plain.function = callee;
                for (uint32_t i = 0; i < callee->params.size(); ++i) plain.newIndex.push_back(int(i));
                m_queue.push_back(std::move(plain));
            }
            return e;
        }
        std::vector<int> newIndex;
        ir::Function* target = specializeFor(*callee, bindings, newIndex);
        std::vector<ir::Expr*> operands;
        size_t next = 0;
        for (uint32_t i = 0; i < e->operands.size(); ++i) {
            if (next < bindings.size() && bindings[next].first == i) {
                if (newIndex[i] >= 0) operands.push_back(bindings[next].second.data);
                ++next;
                continue;
            }
            operands.push_back(expr(e->operands[i], s));
        }
        for (const auto& [index, path] : bindings)
            for (const Path::Dim& d : path.dims) operands.push_back(toInt(d.index));
        e->callee = target;
        e->operands = std::move(operands);
        return e;
    }

    /// The clone of `callee` for these resource paths (cached by callee and paths).
    ir::Function* specializeFor(const ir::Function& callee, const std::vector<std::pair<uint32_t, Path>>& bindings,
                                std::vector<int>& newIndex) {
        std::string key = std::to_string(reinterpret_cast<uintptr_t>(&callee));
        for (const auto& [index, path] : bindings)
            key += "|" + std::to_string(index) + ":" + path.block + ":" + path.slot + ":" +
                   std::to_string(path.dims.size());
        std::map<uint32_t, bool> boundHere;
        for (const auto& b : bindings) boundHere[b.first] = true;
        newIndex.clear();
        std::vector<ir::Param> params;
        for (uint32_t j = 0; j < callee.params.size(); ++j) {
            const bool drop = boundHere.count(j) && !holdsData(m_module, callee.params[j].type);
            newIndex.push_back(drop ? -1 : int(params.size()));
            if (!drop) params.push_back(callee.params[j]);
        }
        if (auto it = m_clones.find(key); it != m_clones.end()) return it->second;
        ir::Function* clone = cloneFunction(m_module, callee);
        m_module.functions.push_back(clone);
        m_clones[key] = clone;
        FunctionState state;
        state.function = clone;
        state.newIndex = newIndex;
        for (const auto& [index, path] : bindings) {
            Path p;
            p.block = path.block;
            p.slot = path.slot;
            for (size_t k = 0; k < path.dims.size(); ++k) {
                ir::Param extra;
                extra.name = callee.params[index].name + "_index" + (k ? std::to_string(k) : std::string());
                extra.type = m_types.intType();
                const uint32_t at = uint32_t(params.size());
                params.push_back(extra);
                p.dims.push_back({path.dims[k].count, paramRef(at, extra.type, SourceLoc{})});
            }
            if (newIndex[index] >= 0)
                p.data = paramRef(uint32_t(newIndex[index]), callee.params[index].type, SourceLoc{});
            state.bound[index] = std::move(p);
        }
        clone->params = std::move(params);
        m_processed.insert(clone);
        m_queue.push_back(std::move(state));
        return clone;
    }

    void stmt(ir::Stmt* st, FunctionState& s) {
        if (!st) return;
        if (st->op == StmtOp::Var && st->local && holdsResources(m_module, st->local->type)) {
            if (!st->expr || !isPath(st->expr, s)) {
                s.aliases[st->local].poisoned = true;  // its uses are this error's fallout: no more messages
                if (st->expr)
                    unsupported(*st->expr, "a local that holds resources initialised with this value");
                else
                    m_diagnostics.report(
                        DiagCode::NotAvailableYet, SourceSpan{st->loc, 0},
                        "the GLSL targets do not support a local that holds resources without an initializer yet");
                m_failed = true;
                return;
            }
            s.aliases[st->local] = resolve(st->expr, s);
            if (m_failed) s.aliases[st->local].poisoned = true;
            st->op = StmtOp::Block;  // the local is an alias of its path now: nothing to declare
            st->local = nullptr;
            st->expr = nullptr;
            return;
        }
        st->expr = expr(st->expr, s);
        st->step = expr(st->step, s);
        stmt(st->init, s);
        stmt(st->body, s);
        stmt(st->elseBody, s);
        for (ir::Stmt* c : st->children) stmt(c, s);
    }

    /// Struct types that held resources keep their data fields only; Field indices follow.
    void pruneStructs() {
        std::map<const ir::Type*, std::vector<int>> remap;
        std::map<const ir::Type*, std::vector<ir::Field>> kept;
        for (ir::StructDef* def : m_module.structs) {
            if (!def->type || !holdsResources(m_module, def->type)) continue;
            std::vector<int>& map = remap[def->type];
            for (const ir::Field& f : def->fields) {
                const bool keep = holdsData(m_module, f.type);
                map.push_back(keep ? int(kept[def->type].size()) : -1);
                if (keep) kept[def->type].push_back(f);
            }
        }
        for (ir::Function* f : m_processed)
            forEachExpr(f->body, [&](ir::Expr* e) {
                if (e->op != ExprOp::Field) return;
                auto it = remap.find(e->operands[0]->type);
                if (it == remap.end()) return;
                if (e->index >= it->second.size() || it->second[e->index] < 0) {
                    if (!m_failed) internal(*e, "a resource field read as data");  // else: a reported error's fallout
                    return;
                }
                e->index = uint32_t(it->second[e->index]);
            });
        std::vector<ir::StructDef*> structs;
        for (ir::StructDef* def : m_module.structs) {
            auto it = kept.find(def->type);
            if (it != kept.end() || remap.count(def->type)) {
                def->fields = it != kept.end() ? it->second : std::vector<ir::Field>{};
                if (def->fields.empty()) {
                    m_module.instanceOf.erase(def->type);
                    continue;
                }
            }
            structs.push_back(def);
        }
        m_module.structs = std::move(structs);
    }

    ir::Module& m_module;
    TypeSource& m_types;
    ResourceLegalization& m_out;
    DiagnosticSink& m_diagnostics;
    std::deque<FunctionState> m_queue;
    std::set<ir::Function*> m_processed;
    std::map<std::string, ir::Function*> m_clones;
    std::map<std::string, ir::Global*> m_resources;
    std::map<std::string, ir::Global*> m_blocks;
    bool m_failed = false;
};

}  // namespace

const ResourceGlobal* ResourceLegalization::findResource(const ir::Global* g) const {
    for (const ResourceGlobal& r : resources)
        if (r.global == g) return &r;
    return nullptr;
}

const UniformBlockGlobal* ResourceLegalization::findUniformBlock(const ir::Global* g) const {
    for (const UniformBlockGlobal& b : uniformBlocks)
        if (b.global == g) return &b;
    return nullptr;
}

bool legalizeResources(ir::Module& module, ir::Function& entry, TypeSource& types, ResourceLegalization& out,
                       DiagnosticSink& diagnostics) {
    return Legalizer(module, types, out, diagnostics).run(entry);
}

}  // namespace facet::compiler::passes
