# The compiler, one library per stage (design.md section 3): core (sources, diagnostics) <- syntax (lexer,
# preprocessor) <- ast <- parser <- sema <- driver; sema <- layout (type layouts, parameter bindings).
# glslang/ is the bridge to glslang and spirv-val.
add_subdirectory(glslang)
add_subdirectory(core)
add_subdirectory(syntax)
add_subdirectory(ast)
add_subdirectory(parser)
add_subdirectory(sema)
add_subdirectory(ir)
add_subdirectory(lower)
add_subdirectory(passes)
add_subdirectory(layout)
add_subdirectory(targets/glsl)
add_subdirectory(api)
add_subdirectory(driver)
