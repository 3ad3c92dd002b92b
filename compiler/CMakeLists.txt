# The compiler, one library per stage (docs/architecture.md, "Layering"): core (sources, diagnostics) <- syntax
# (lexer, preprocessor) <- parser (with ast) <- sema <- ir <- lower, passes <- targets/glsl (with layout, which
# needs sema only) <- api (the Session) <- driver (facetc). glslang/ is the bridge to glslang and spirv-val.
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
