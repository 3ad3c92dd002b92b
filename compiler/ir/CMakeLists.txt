# facet_compiler_ir: the IR's data structures, its text printer and its validator (no passes here).
add_library(facet_compiler_ir STATIC src/Ir.cpp src/IrPrinter.cpp src/IrValidator.cpp)
target_include_directories(facet_compiler_ir PUBLIC include)
target_link_libraries(facet_compiler_ir PUBLIC facet_compiler_sema)
