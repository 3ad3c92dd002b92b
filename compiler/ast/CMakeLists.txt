# facet_compiler_ast: the AST's node classes, the arena context that owns them, traversal and the printer.
add_library(facet_compiler_ast STATIC src/Arena.cpp src/AstPrinter.cpp src/AstWalk.cpp src/Node.cpp)
target_include_directories(facet_compiler_ast PUBLIC include)
target_link_libraries(facet_compiler_ast PUBLIC facet_compiler_core)
