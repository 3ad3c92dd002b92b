#pragma once
// The substitution that replaces an entry point's generic parameters by the arguments of a request (in the
// order of its generic parameter list), shared by the entry's binding parameters and its vertex inputs.
#include <vector>

#include "facet/compiler/ast/Decl.h"
#include "facet/compiler/sema/Type.h"

namespace facet::compiler::layout {

inline ast::Substitution entrySubstitution(const ast::FuncDecl& entry, const std::vector<ast::GenericArg>& args) {
    ast::Substitution subst;
    if (entry.generics)
        for (uint32_t i = 0; i < entry.generics->params.size() && i < args.size(); ++i)
            subst.map.push_back({entry.generics->params[i], args[i]});
    return subst;
}

}  // namespace facet::compiler::layout
