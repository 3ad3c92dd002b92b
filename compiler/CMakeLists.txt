# The compiler, one library per stage (design.md section 3): core (sources, diagnostics) <- syntax (lexer,
# preprocessor) <- parser (+ ast) <- sema <- driver. glslang/ is the bridge to glslang and spirv-val.
add_subdirectory(glslang)
add_subdirectory(core)
add_subdirectory(syntax)
add_subdirectory(driver)
