#include "facet/compiler/targets/TextureSamplerUses.h"

#include <optional>
#include <unordered_map>

#include "facet/compiler/ir/IrPrinter.h"
#include "facet/compiler/passes/IrUtil.h"

namespace facet::compiler::targets {

namespace {

using ast::ResourceKind;
using ast::TypeKind;
using ir::ExprOp;

/// A texture or sampler named by a path from a struct value (or from the loose parameters).
struct UsePath {
    const ast::Type* owner = nullptr;
    std::string path;
    std::vector<std::pair<uint32_t, const ir::Expr*>> dims;  // array count and index, outermost first
    bool throughParameter = false;  // a resource parameter, named as the loose parameter it is in an entry
};

std::optional<UsePath> pathOf(const ir::Expr* e, const ir::Function& f) {
    switch (e->op) {
        case ExprOp::GlobalRef: {
            UsePath p;
            const ast::Type* t = e->global->type;
            if (t->kind == TypeKind::Resource && t->resource == ResourceKind::ParameterBlock)
                p.owner = t->element;
            else
                p.path = e->global->name;
            return p;
        }
        case ExprOp::ParamRef: {
            if (e->index >= f.params.size()) return std::nullopt;
            const ast::Type* t = f.params[e->index].type;
            UsePath p;
            if (t->kind == TypeKind::Resource && t->resource == ResourceKind::ParameterBlock)
                p.owner = t->element;
            else if (t->kind == TypeKind::Struct)
                p.owner = t;
            else if (t->kind == TypeKind::Resource || t->kind == TypeKind::Array) {
                // A resource parameter: in an entry point it is the loose uniform parameter of its name; in
                // any other function its uses are the callers' (the pair is then skipped, as it names none).
                p.path = f.params[e->index].name;
                p.throughParameter = true;
            } else
                return std::nullopt;
            return p;
        }
        case ExprOp::Deref: {
            auto p = pathOf(e->operands[0], f);
            if (!p || !p->dims.empty()) return std::nullopt;
            // A ConstantBuffer<T>'s resources are slots of the block holding it, named on from its path.
            if (e->operands[0]->type->resource == ResourceKind::ConstantBuffer) return p;
            if (e->operands[0]->type->resource != ResourceKind::ParameterBlock) return std::nullopt;
            UsePath q;
            q.owner = e->type;  // a nested block is laid out (and paired) as its element type alone
            return q;
        }
        case ExprOp::Field: {
            auto p = pathOf(e->operands[0], f);
            if (!p) return std::nullopt;
            p->path = p->path.empty() ? std::string(e->name) : p->path + "." + std::string(e->name);
            return p;
        }
        case ExprOp::Index: {
            const ast::Type* array = e->operands[0]->type;
            if (array->kind != TypeKind::Array || !array->count.isConst()) return std::nullopt;
            auto p = pathOf(e->operands[0], f);
            if (!p) return std::nullopt;
            p->dims.push_back({uint32_t(array->count.value), e->operands[1]});
            return p;
        }
        default:
            return std::nullopt;
    }
}

uint32_t elementCountOf(const UsePath& p) {
    uint32_t n = 1;
    for (const auto& d : p.dims) n *= d.first;
    return n;
}

/// The flattened element when every index is a constant.
std::optional<uint32_t> constantElement(const UsePath& p) {
    uint32_t element = 0;
    for (const auto& [count, index] : p.dims) {
        if (index->op != ExprOp::ConstInt || index->intValue < 0 || uint64_t(index->intValue) >= count)
            return std::nullopt;
        element = element * count + uint32_t(index->intValue);
    }
    return element;
}

bool sameIndices(const UsePath& a, const UsePath& b, const ir::Function& f) {
    if (a.dims.size() != b.dims.size()) return false;
    for (size_t i = 0; i < a.dims.size(); ++i)
        if (a.dims[i].first != b.dims[i].first ||
            ir::printExpr(*a.dims[i].second, &f) != ir::printExpr(*b.dims[i].second, &f))
            return false;
    return true;
}

/// The calls of each function, so a use through a function's resource parameters reaches its callers' arguments.
using CallSites = std::unordered_map<const ir::Function*, std::vector<std::pair<const ir::Function*, const ir::Expr*>>>;

/// A texture or sampler operand, with the function whose expression it is.
struct Operand {
    const ir::Expr* expr = nullptr;
    const ir::Function* function = nullptr;
};

/// The parameter `e` reads when it is a whole resource parameter of `f` (not a field or element of one).
std::optional<uint32_t> resourceParameter(const ir::Expr* e, const ir::Function& f) {
    if (e->op != ExprOp::ParamRef || e->index >= f.params.size()) return std::nullopt;
    if (f.params[e->index].type->kind != TypeKind::Resource) return std::nullopt;
    return e->index;
}

void addPathUses(const UsePath& tex, const std::optional<UsePath>& samp, const ir::Function* indicesOf,
                 layout::TextureSamplerUses& out);

void addUses(Operand texture, Operand sampler, const CallSites& calls, layout::TextureSamplerUses& out, int depth = 0) {
    auto tex = pathOf(texture.expr, *texture.function);
    if (!tex) return;
    std::optional<UsePath> samp;
    if (sampler.expr) {
        samp = pathOf(sampler.expr, *sampler.function);
        if (!samp || samp->owner != tex->owner) return;
    }
    // Indices are compared as text only within one function (a parameter's name means nothing in another).
    const bool oneFunction = !sampler.expr || sampler.function == texture.function;
    addPathUses(*tex, samp, oneFunction ? texture.function : nullptr, out);
    // A helper's parameter stands for each argument its callers pass (`sampleIt(gTex, gSamp, uv)`): the use
    // holds for those too, so the caller's texture and sampler are paired (to a bounded depth of calls).
    if (depth >= 8) return;
    for (const Operand* side : {&texture, &sampler}) {
        if (!side->expr) continue;
        const std::optional<uint32_t> param = resourceParameter(side->expr, *side->function);
        if (!param) continue;
        auto sites = calls.find(side->function);
        if (sites == calls.end()) continue;
        for (const auto& [caller, call] : sites->second) {
            if (*param >= call->operands.size()) continue;
            Operand t = texture, s = sampler;
            // Both operands of this function's parameters are replaced at once (the pair of one call).
            if (auto p = resourceParameter(texture.expr, *texture.function); p && texture.function == side->function)
                t = {call->operands[*p], caller};
            if (s.expr)
                if (auto p = resourceParameter(sampler.expr, *sampler.function); p && sampler.function == side->function)
                    s = {call->operands[*p], caller};
            addUses(t, s, calls, out, depth + 1);
        }
        break;  // the other side, if also a parameter of the same function, was replaced with this one
    }
}

void addPathUses(const UsePath& tex, const std::optional<UsePath>& samp, const ir::Function* indicesOf,
                 layout::TextureSamplerUses& out) {
    const bool throughParameters = tex.throughParameter || (samp && samp->throughParameter);
    auto add = [&](uint32_t te, uint32_t se) {
        layout::TextureSamplerUse use;
        use.owner = tex.owner;
        use.texture = tex.path;
        use.textureElement = te;
        use.throughParameters = throughParameters;
        if (samp) {
            use.sampler = samp->path;
            use.samplerElement = se;
        }
        for (const layout::TextureSamplerUse& u : out)
            if (u.owner == use.owner && u.texture == use.texture && u.textureElement == te &&
                u.sampler == use.sampler && u.samplerElement == use.samplerElement &&
                u.throughParameters == use.throughParameters)
                return;
        out.push_back(use);
    };
    const std::optional<uint32_t> te = constantElement(tex);
    const std::optional<uint32_t> se = samp ? constantElement(*samp) : std::optional<uint32_t>(0);
    const uint32_t texCount = elementCountOf(tex), sampCount = samp ? elementCountOf(*samp) : 1;
    if (te && se) return add(*te, *se);
    if (!te && samp && !se && indicesOf && sameIndices(tex, *samp, *indicesOf)) {
        for (uint32_t k = 0; k < texCount; ++k) add(k, k);  // items[i].tex with items[i].s
        return;
    }
    for (uint32_t t = 0; t < texCount; ++t) {
        if (te && t != *te) continue;
        for (uint32_t s = 0; s < sampCount; ++s)
            if (!se || s == *se) add(t, s);
    }
}

bool isSampledTexture(const ast::Type* t) {
    return t->kind == TypeKind::Resource && t->resource <= ResourceKind::TextureCubeArray;
}

}  // namespace

layout::TextureSamplerUses collectTextureSamplerUses(const ir::Module& generic) {
    CallSites calls;
    for (ir::Function* f : generic.functions)
        passes::forEachExpr(f->body, [&](ir::Expr* e) {
            if (e->op == ExprOp::Call && e->callee) calls[e->callee].push_back({f, e});
        });
    layout::TextureSamplerUses uses;
    for (ir::Function* f : generic.functions)
        passes::forEachExpr(f->body, [&](ir::Expr* e) {
            if (e->operands.empty() || !e->operands[0]->type || !isSampledTexture(e->operands[0]->type)) return;
            if (e->op == ExprOp::ResourceCall) {
                const std::string_view m = e->name;
                const bool withSampler = m.rfind("Sample", 0) == 0 || m == "Gather";
                const ir::Expr* sampler = withSampler && e->operands.size() > 1 ? e->operands[1] : nullptr;
                addUses({e->operands[0], f}, {sampler, f}, calls, uses);
            } else if (e->op == ExprOp::Index) {
                addUses({e->operands[0], f}, {nullptr, f}, calls, uses);
            }
        });
    return uses;
}

}  // namespace facet::compiler::targets
