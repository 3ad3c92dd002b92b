#include "DefaultMatrixLayout.h"

namespace facet::compiler {

namespace {

bool holdsMatrix(const ir::Type* t) {
    while (t && t->kind == ast::TypeKind::Array) t = t->element;
    return t && t->kind == ast::TypeKind::Matrix;
}

}  // namespace

void applyDefaultMatrixLayout(ir::Module& module, layout::MatrixLayout defaultLayout) {
    if (defaultLayout != layout::MatrixLayout::ColumnMajor) return;  // row-major is what the IR assumes
    for (ir::StructDef* s : module.structs)
        for (ir::Field& f : s->fields)
            if (holdsMatrix(f.type) && !f.rowMajor) f.columnMajor = true;
    for (ir::Global* g : module.globals)
        if (holdsMatrix(g->type) && !g->rowMajor) g->columnMajor = true;
}

}  // namespace facet::compiler
