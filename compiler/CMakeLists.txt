# The compiler, one library per stage (design.md section 3): core (sources, diagnostics) <- syntax (lexer,
# preprocessor) <- ast <- parser <- sema <- driver. glslang/ is the bridge to glslang and spirv-val.
add_subdirectory(glslang)
add_subdirectory(core)
add_subdirectory(syntax)
add_subdirectory(ast)
add_subdirectory(parser)
add_subdirectory(sema)
add_subdirectory(driver)
