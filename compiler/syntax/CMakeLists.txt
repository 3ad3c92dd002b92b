# facet_compiler_syntax: tokens, the lexer and the preprocessor.
add_library(facet_compiler_syntax STATIC
  src/Token.cpp
  src/Lexer.cpp
  src/Preprocessor.cpp
  src/PreprocessorConditionals.cpp
  src/PreprocessorExpansion.cpp
  src/PreprocessorExpression.cpp
  src/PreprocessorIncludes.cpp
  src/PreprocessorMacros.cpp
  src/PreprocessorOperators.cpp)
target_include_directories(facet_compiler_syntax PUBLIC include)
target_link_libraries(facet_compiler_syntax PUBLIC facet_compiler_core)
