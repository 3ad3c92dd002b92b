#include "facet/compiler/targets/TextureSamplerUses.h"

#include <optional>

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
            else
                return std::nullopt;  // a resource parameter: its uses are the callers'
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

void addUses(const ir::Expr* texture, const ir::Expr* sampler, const ir::Function& f, layout::TextureSamplerUses& out) {
    auto tex = pathOf(texture, f);
    if (!tex) return;
    std::optional<UsePath> samp;
    if (sampler) {
        samp = pathOf(sampler, f);
        if (!samp || samp->owner != tex->owner) return;
    }
    auto add = [&](uint32_t te, uint32_t se) {
        layout::TextureSamplerUse use;
        use.owner = tex->owner;
        use.texture = tex->path;
        use.textureElement = te;
        if (samp) {
            use.sampler = samp->path;
            use.samplerElement = se;
        }
        for (const layout::TextureSamplerUse& u : out)
            if (u.owner == use.owner && u.texture == use.texture && u.textureElement == te &&
                u.sampler == use.sampler && u.samplerElement == use.samplerElement)
                return;
        out.push_back(use);
    };
    const std::optional<uint32_t> te = constantElement(*tex);
    const std::optional<uint32_t> se = samp ? constantElement(*samp) : std::optional<uint32_t>(0);
    const uint32_t texCount = elementCountOf(*tex), sampCount = samp ? elementCountOf(*samp) : 1;
    if (te && se) return add(*te, *se);
    if (!te && samp && !se && sameIndices(*tex, *samp, f)) {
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
    layout::TextureSamplerUses uses;
    for (ir::Function* f : generic.functions)
        passes::forEachExpr(f->body, [&](ir::Expr* e) {
            if (e->operands.empty() || !e->operands[0]->type || !isSampledTexture(e->operands[0]->type)) return;
            if (e->op == ExprOp::ResourceCall) {
                const std::string_view m = e->name;
                const bool withSampler = m.rfind("Sample", 0) == 0 || m == "Gather";
                addUses(e->operands[0], withSampler && e->operands.size() > 1 ? e->operands[1] : nullptr, *f, uses);
            } else if (e->op == ExprOp::Index) {
                addUses(e->operands[0], nullptr, *f, uses);
            }
        });
    return uses;
}

}  // namespace facet::compiler::targets
