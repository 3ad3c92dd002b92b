# Compiler tests, one executable per stage; each stage's folder owns its CMakeLists.txt.
add_subdirectory(core)
add_subdirectory(preprocessor)
add_subdirectory(parser)
add_subdirectory(driver)
add_subdirectory(sema)
add_subdirectory(layout)
add_subdirectory(ir)
