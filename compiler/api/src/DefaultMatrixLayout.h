#pragma once
// The session's default matrix layout (SessionDesc::defaultMatrixLayout, facetc's -matrix-layout-*) applied to
// the lowered IR: with a column-major default, every matrix field and global written without `row_major` is
// marked column-major, which the GLSL writer stores and reads as a `column_major` one, so the code agrees with
// the layouts TypeLayoutBuilder computes under the same default.
#include "facet/compiler/Session.h"
#include "facet/compiler/ir/Ir.h"
#include "facet/compiler/layout/LayoutRules.h"

namespace facet::compiler {

/// The session's option as the layout's enum.
inline layout::MatrixLayout layoutMatrixLayout(MatrixLayout m) {
    return m == MatrixLayout::ColumnMajor ? layout::MatrixLayout::ColumnMajor : layout::MatrixLayout::RowMajor;
}

void applyDefaultMatrixLayout(ir::Module& module, layout::MatrixLayout defaultLayout);

}  // namespace facet::compiler
