# Every external dependency is found here, once; the rest of the build links the target names in the comments
# (docs/architecture.md, "Layering").
find_package(Vulkan REQUIRED)                 # Vulkan::Vulkan
find_package(Threads REQUIRED)                # must come before glslang, or its config fails
find_package(glslang 12 CONFIG REQUIRED)      # glslang::glslang glslang::SPIRV glslang::glslang-default-resource-limits
find_package(SPIRV-Tools CONFIG REQUIRED)     # SPIRV-Tools-static (in-process spirv-val)
find_package(SPIRV-Tools-opt CONFIG REQUIRED) # SPIRV-Tools-opt (facetc -O1..-O3)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)   # PkgConfig::OSMESA
pkg_check_modules(EGL    REQUIRED IMPORTED_TARGET egl)      # PkgConfig::EGL
pkg_check_modules(STB    REQUIRED IMPORTED_TARGET stb)      # PkgConfig::STB
find_package(glm CONFIG REQUIRED)             # glm::glm
find_package(glfw3 3.3 CONFIG REQUIRED)       # glfw
find_package(TinyGLTF CONFIG REQUIRED)        # TinyGLTF::TinyGLTF
if(FACET_BUILD_TESTS)
  find_package(GTest REQUIRED)                # GTest::gtest GTest::gtest_main
  find_package(nlohmann_json 3 CONFIG REQUIRED)  # nlohmann_json::nlohmann_json (tests read JSON as other tools do)
endif()
