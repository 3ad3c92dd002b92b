# facet_compiler_sema: the semantic checker (types, the builtin library, lookup, declarations, expressions,
# statements, generics and conformance).
add_library(facet_compiler_sema STATIC
  src/Type.cpp
  src/IntExprs.cpp
  src/BuiltinTypes.cpp
  src/Intrinsics.cpp
  src/Conversions.cpp
  src/SemanticChecker.cpp
  src/Modules.cpp
  src/Access.cpp
  src/RayTracingModule.cpp
  src/Lookup.cpp
  src/Extensions.cpp
  src/WhereClauses.cpp
  src/ResolveTypes.cpp
  src/CheckDecls.cpp
  src/SpecializationParams.cpp
  src/Conformance.cpp
  src/CheckExprs.cpp
  src/CheckOperators.cpp
  src/ByteAddressAccess.cpp
  src/CheckCalls.cpp
  src/CheckMembers.cpp
  src/CheckInit.cpp
  src/CheckStmts.cpp
  src/Existentials.cpp
  src/WitnessQuery.cpp
  src/FieldQuery.cpp
  src/ControlFlow.cpp
  src/CoreInterfaces.cpp
  src/GenericMath.cpp
  src/CoreMethodCalls.cpp
  src/UserAttributes.cpp
  src/UnsupportedNames.cpp
  src/Reinterpret.cpp)
target_include_directories(facet_compiler_sema PUBLIC include)
target_link_libraries(facet_compiler_sema PUBLIC facet_compiler_parser)
