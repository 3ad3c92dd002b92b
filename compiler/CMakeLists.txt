# The compiler. For now only its glslang bridge exists (GLSL -> SPIR-V in process, and spirv-val), which the
# Vulkan back end of the compiler will also use.
add_subdirectory(glslang)
