# facet_compiler_passes: the IR passes (specialization first; one file per pass, each saying what holds after it).
# The target passes (LegalizeResources, LegalizeEntryPoint, RemoveDeadCode) prepare a kernel for GLSL.
add_library(facet_compiler_passes STATIC
  src/Specialize.cpp
  src/IrUtil.cpp
  src/LegalizeResources.cpp
  src/LegalizeEntryPoint.cpp
  src/DistanceVaryings.cpp
  src/SystemValues.cpp
  src/RemoveDeadCode.cpp)
target_include_directories(facet_compiler_passes PUBLIC include)
target_link_libraries(facet_compiler_passes PUBLIC facet_compiler_ir facet_compiler_sema facet_common)
