# facet_compiler_parser: tokens to the AST (docs/architecture.md, "The flow"), with error recovery and nesting
# limits.
add_library(facet_compiler_parser STATIC
  src/Parser.cpp
  src/ParserBlockDecls.cpp
  src/ParserDecls.cpp
  src/ParserDeclarators.cpp
  src/ParserExprs.cpp
  src/ParserKeywords.cpp
  src/ParserLiterals.cpp
  src/ParserStmts.cpp
  src/ParserTypes.cpp)
target_include_directories(facet_compiler_parser PUBLIC include)
target_link_libraries(facet_compiler_parser PUBLIC facet_compiler_ast facet_compiler_syntax)
