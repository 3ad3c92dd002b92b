# facet_compiler_lower: checked AST -> IR (generic code stays generic; specialization is a later pass).
add_library(facet_compiler_lower STATIC src/LowerDecls.cpp src/LowerExprs.cpp src/LowerCalls.cpp src/LowerStmts.cpp src/LowerInit.cpp
            src/LowerBreaks.cpp src/LowerByteAddress.cpp src/LowerMatrixSwizzles.cpp
            src/LowerMembers.cpp src/LowerWitnesses.cpp src/LowerExistentials.cpp src/LowerCoreMethods.cpp
            src/LowerGenericDefaults.cpp)
target_include_directories(facet_compiler_lower PUBLIC include)
target_link_libraries(facet_compiler_lower PUBLIC facet_compiler_ir facet_compiler_sema)
