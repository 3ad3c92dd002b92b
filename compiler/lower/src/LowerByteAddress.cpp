// Typed byte-address buffer access (the checker's ByteAddressAccess.cpp admits it): `buffer.Load<T>(offset)`
// becomes T built from word loads, `buffer.Store<T>(offset, value)` a block of word stores. Slang lays T out at
// its natural layout; with the 32-bit leaves the checker admits, leaf k of T (in declaration order: vector
// components, array elements, fields with the base part first) is the word at offset + 4k.
#include "LowererImpl.h"

namespace facet::compiler::lower {



namespace {

/// The byte-address buffer expression and the method name of `buffer.Load<T>(...)` / `buffer.Store(...)`.
MemberExpr* byteAddressCallee(CallExpr* call) {
    Expr* callee = Lowerer::stripParensOf(call->callee);
    if (auto* app = callee->as<GenericAppExpr>()) callee = Lowerer::stripParensOf(app->base);
    auto* member = callee->as<MemberExpr>();
    if (!member || !member->base->type || member->base->type->kind != TypeKind::Resource) return nullptr;
    const ResourceKind kind = member->base->type->resource;
    if (kind != ResourceKind::ByteAddressBuffer && kind != ResourceKind::RWByteAddressBuffer) return nullptr;
    return member;
}

}  // namespace

Type* Lowerer::typedByteAddressType(CallExpr* call, std::string_view method) {
    MemberExpr* member = byteAddressCallee(call);
    if (!member || member->member.text() != method) return nullptr;
    const std::vector<GenericArg>& args = m_checker.genericArguments(call);
    return args.size() == 1 ? args[0].type : nullptr;
}

ir::Expr* Lowerer::byteAddressOffset(ir::Expr* base, uint32_t word, SourceLoc loc) {
    if (word == 0) return base;
    ir::Expr* sum = m_module->newExpr(ExprOp::Binary, m_types.uintType(), loc);
    sum->binaryOp = BinaryOp::Add;
    sum->operands = {base, constInt(int64_t(word) * 4, m_types.uintType(), loc)};
    return sum;
}

void Lowerer::forEachByteAddressLeaf(Type* type, const std::function<ir::Expr*()>& path,
                                     const std::function<void(ir::Expr* leaf, Type* leafType)>& visit, SourceLoc loc) {
    switch (type->kind) {
        case TypeKind::Scalar: visit(path(), type); return;
        case TypeKind::Vector:
            for (uint32_t i = 0; i < type->cols; ++i) {
                Type* scalar = m_types.scalar(type->scalar);
                visit(
                    [&] {
                        ir::Expr* c = m_module->newExpr(ExprOp::Swizzle, scalar, loc);
                        c->index = 1;
                        c->swizzle[0] = uint8_t(i);
                        c->operands.push_back(path());
                        return c;
                    }(),
                    scalar);
            }
            return;
        case TypeKind::Array:
            for (int64_t i = 0; i < type->count.value; ++i)
                forEachByteAddressLeaf(
                    type->element,
                    [&] {
                        ir::Expr* e = m_module->newExpr(ExprOp::Index, type->element, loc);
                        e->operands = {path(), constInt(i, m_types.intType(), loc)};
                        return e;
                    },
                    visit, loc);
            return;
        case TypeKind::Struct: {
            ir::StructDef* def = m_module->structOf[structOf(type)];
            std::vector<Type*> fields = fieldTypes(type);
            for (size_t i = 0; def && i < def->fields.size() && i < fields.size(); ++i)
                forEachByteAddressLeaf(
                    fields[i],
                    [&] {
                        ir::Expr* e = m_module->newExpr(ExprOp::Field, fields[i], loc);
                        e->index = uint32_t(i);
                        e->name = def->fields[i].name;
                        e->operands.push_back(path());
                        return e;
                    },
                    visit, loc);
            return;
        }
        default: return;  // the checker admits nothing else
    }
}

ir::Expr* Lowerer::byteAddressValue(Type* type, const std::function<ir::Expr*(Type* leafType)>& nextLeaf, SourceLoc loc) {
    switch (type->kind) {
        case TypeKind::Scalar: return nextLeaf(type);
        case TypeKind::Vector: {
            ir::Expr* c = m_module->newExpr(ExprOp::Construct, type, loc);
            for (uint32_t i = 0; i < type->cols; ++i) c->operands.push_back(nextLeaf(m_types.scalar(type->scalar)));
            return c;
        }
        case TypeKind::Array: {
            ir::Expr* c = m_module->newExpr(ExprOp::Construct, type, loc);
            for (int64_t i = 0; i < type->count.value; ++i) c->operands.push_back(byteAddressValue(type->element, nextLeaf, loc));
            return c;
        }
        case TypeKind::Struct: {
            ir::Expr* c = m_module->newExpr(ExprOp::Construct, type, loc);
            for (Type* field : fieldTypes(type)) c->operands.push_back(byteAddressValue(field, nextLeaf, loc));
            return c;
        }
        default: return zeroValue(type, loc);  // the checker admits nothing else
    }
}

ir::Expr* Lowerer::lowerTypedByteAddressLoad(CallExpr* call, Type* type) {
    MemberExpr* member = byteAddressCallee(call);
    Expr* offset = call->args[0];
    // The offset is read once per word: it is evaluated again for each, so it must not change anything.
    if (hasSideEffects(offset))
        return unsupported(*offset, "a typed byte-address Load<T> whose offset has side effects (store it in a variable first)",
                           call->type);
    const SourceLoc loc = call->span.begin;
    uint32_t word = 0;
    return byteAddressValue(
        type,
        [&](Type* leafType) {
            ir::Expr* load = m_module->newExpr(ExprOp::ResourceCall, m_types.uintType(), loc);
            load->name = "Load";
            load->operands = {lowerExpr(member->base),
                              byteAddressOffset(coerce(lowerExpr(offset), m_types.uintType()), word++, loc)};
            if (leafType->scalar == ScalarKind::UInt) return load;
            ir::Expr* bits = m_module->newExpr(ExprOp::Intrinsic, leafType, loc);
            bits->name = leafType->scalar == ScalarKind::Float ? "asfloat" : "asint";
            bits->operands.push_back(load);
            return bits;
        },
        loc);
}

ir::Stmt* Lowerer::lowerTypedByteAddressStore(CallExpr* call, Type* type) {
    MemberExpr* member = byteAddressCallee(call);
    const SourceLoc loc = call->span.begin;
    // { uint offset = ...; T value = ...; buffer.Store(offset + 4k, asuint(leaf k)) for every leaf }
    ir::Stmt* block = m_module->newStmt(StmtOp::Block, loc);
    auto declare = [&](const char* name, Type* t, ir::Expr* init) {
        ir::Local* local = m_module->newLocal(*m_function, name, t, nullptr);
        ir::Stmt* var = m_module->newStmt(StmtOp::Var, loc);
        var->local = local;
        var->expr = init;
        block->children.push_back(var);
        return local;
    };
    auto ref = [&](ir::Local* local) {
        ir::Expr* e = m_module->newExpr(ExprOp::LocalRef, local->type, loc);
        e->local = local;
        return e;
    };
    ir::Local* offset = declare("storeOffset", m_types.uintType(), coerce(lowerExpr(call->args[0]), m_types.uintType()));
    ir::Local* value = declare("storeValue", type, coerce(lowerExpr(call->args[1]), type));
    uint32_t word = 0;
    forEachByteAddressLeaf(
        type, [&] { return ref(value); },
        [&](ir::Expr* leaf, Type* leafType) {
            ir::Expr* bits = leaf;
            if (leafType->scalar != ScalarKind::UInt) {
                bits = m_module->newExpr(ExprOp::Intrinsic, m_types.uintType(), loc);
                bits->name = "asuint";
                bits->operands.push_back(leaf);
            }
            ir::Expr* store = m_module->newExpr(ExprOp::ResourceCall, m_types.voidType(), loc);
            store->name = "Store";
            store->operands = {lowerExpr(member->base), byteAddressOffset(ref(offset), word++, loc), bits};
            ir::Stmt* eval = m_module->newStmt(StmtOp::Eval, loc);
            eval->expr = store;
            block->children.push_back(eval);
        },
        loc);
    return block;
}

}  // namespace facet::compiler::lower
