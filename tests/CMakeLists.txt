# The test suite (ctest). GPU tests run on every backend in FACET_BACKENDS (default: all three); a requested
# backend that does not start fails its tests.
include(GoogleTest)

# The drivers' environment (lavapipe/llvmpipe, shader cache in the build tree) and the LeakSanitizer
# suppressions are set by harness/TestMain.cpp, the main() of every test executable.
add_library(facet_test_main STATIC harness/TestMain.cpp)
target_link_libraries(facet_test_main PUBLIC GTest::gtest PRIVATE ${CMAKE_DL_LIBS})
target_compile_definitions(facet_test_main PRIVATE FACET_BUILD_DIR="${CMAKE_BINARY_DIR}")
# Every test sees the shared golden-file helper (harness/Golden.h).
target_include_directories(facet_test_main PUBLIC harness)

add_library(facet_test_harness STATIC harness/GpuHarness.cpp harness/GpuTest.cpp)
target_include_directories(facet_test_harness PUBLIC harness)
target_link_libraries(facet_test_harness PUBLIC facet_backends facet_common GTest::gtest)

function(facet_add_gtest target)
  gtest_discover_tests(${target} DISCOVERY_MODE PRE_TEST ${ARGN})
endfunction()

# Unit tests of the neutral layers (no GPU).
add_executable(facet_unit_tests
  unit/BlockLayoutTest.cpp
  unit/CommandEncoderTest.cpp
  unit/ImageTest.cpp
  unit/NullDevice.cpp)
target_link_libraries(facet_unit_tests PRIVATE facet_rhi facet_common facet_test_main)
facet_add_gtest(facet_unit_tests)

# GPU tests, written once, run on every backend.
add_executable(facet_gpu_tests
  gpu/BasicScenes.cpp
  gpu/ComputeTest.cpp
  gpu/CrossBackendRenderTest.cpp
  gpu/ErrorPathTest.cpp
  gpu/ResourceScenes.cpp
  gpu/ResourceTest.cpp
  gpu/SceneHelpers.cpp
  gpu/TexelBufferTest.cpp)
target_link_libraries(facet_gpu_tests PRIVATE facet_test_harness facet_test_main)
facet_add_gtest(facet_gpu_tests)

# Unavailable backends: each case runs with the backend removed from its environment.
add_executable(facet_unavailable_backend_test gpu/UnavailableBackendTest.cpp)
target_link_libraries(facet_unavailable_backend_test PRIVATE facet_test_harness facet_test_main)
function(facet_unavailable name backend message)
  add_test(NAME UnavailableBackend.${name} COMMAND facet_unavailable_backend_test)
  set_tests_properties(UnavailableBackend.${name} PROPERTIES ENVIRONMENT
    "FACET_EXPECT_UNAVAILABLE=${backend};FACET_EXPECT_MESSAGE=${message};${ARGN}")
endfunction()
facet_unavailable(VulkanWithoutDriver vulkan "no Vulkan" "VK_DRIVER_FILES=/nonexistent/icd.json")
facet_unavailable(VulkanValidationLayerMissing vulkan "VK_LAYER_KHRONOS_validation"
  "VK_DRIVER_FILES=/usr/share/vulkan/icd.d/lvp_icd.x86_64.json;VK_LAYER_PATH=/nonexistent;FACET_EXPECT_VALIDATION=1")
facet_unavailable(GlEglWithoutVendor gl-egl "EGL" "__EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent/vendor.json")

# Lifetime: always built with LeakSanitizer (ASan carries it in sanitizer builds).
add_executable(facet_lifetime_test lifetime/LifetimeTest.cpp)
target_link_libraries(facet_lifetime_test PRIVATE facet_test_harness facet_test_main)
if(NOT FACET_SANITIZE)
  target_compile_options(facet_lifetime_test PRIVATE -fsanitize=leak)
  target_link_options(facet_lifetime_test PRIVATE -fsanitize=leak)
endif()
facet_add_gtest(facet_lifetime_test)

# The RHI demo as a test: every backend, validation on; it fails on any backend message or image mismatch.
# The demo checks rendering and validation; leaks are the lifetime tests' job (their binaries pin the Mesa
# drivers so LeakSanitizer can attribute and suppress Mesa's own leaks, which the demo cannot), so a sanitizer
# build runs the demo without leak detection.
set(FACET_DRIVER_ENV
  "LIBGL_ALWAYS_SOFTWARE=1;VK_DRIVER_FILES=/usr/share/vulkan/icd.d/lvp_icd.x86_64.json;MESA_SHADER_CACHE_DIR=${CMAKE_BINARY_DIR}/mesa-shader-cache;ASAN_OPTIONS=detect_leaks=0")
add_test(NAME RhiDemo.AllBackendsHeadless
         COMMAND facet-rhi-demo --validation --frames 3 --output-dir ${CMAKE_BINARY_DIR}/test-output/rhi-demo)
set_tests_properties(RhiDemo.AllBackendsHeadless PROPERTIES ENVIRONMENT "${FACET_DRIVER_ENV}")
# Presentation to a window (Vulkan swapchain, GL through GLFW's EGL context) on a virtual X display.
find_program(FACET_XVFB_RUN xvfb-run)
if(FACET_XVFB_RUN)
  # A display number from the shell's pid: two runs started at once (two build trees) would otherwise both
  # take :99 with -a, and the first to finish would take the X server away from the other.
  # One backend per X server: with both in one run, the display was gone after the Vulkan window closed in about
  # half the runs on a loaded machine ("X11: Failed to open display" for the gl-egl window); cause not pinned down.
  foreach(backend vulkan gl-egl)
    add_test(NAME RhiDemo.WindowUnderXvfb.${backend}
             COMMAND sh -c "exec ${FACET_XVFB_RUN} -a -n $((100 + $$ % 20000)) \"$0\" --backend $2 --window --validation --frames 5 --output-dir \"$1\""
                     $<TARGET_FILE:facet-rhi-demo> ${CMAKE_BINARY_DIR}/test-output/rhi-demo-window-${backend} ${backend})
    set_tests_properties(RhiDemo.WindowUnderXvfb.${backend} PROPERTIES ENVIRONMENT "${FACET_DRIVER_ENV}"
                         RESOURCE_LOCK xvfb)
  endforeach()
else()
  message(WARNING "xvfb-run not found: the window test is not built (scripts/install-deps.sh installs xvfb)")
endif()
add_subdirectory(compiler)
add_subdirectory(facet-run)  # facet-run's directive parser, input binder and layout converter
add_subdirectory(compute)  # the compute corpus, run by facet-run on every backend
add_subdirectory(layout-driver)  # reflected layouts against the GL driver, SPIR-V decorations, C++ mirrors
add_subdirectory(fuzz)  # the front-end fuzz target's regression inputs (docs/fuzzing.md)
add_subdirectory(paper)  # the paper's forward pass, compiled and rendered on every backend
add_subdirectory(system-values)  # vertex and fragment system values rendered on every backend
add_subdirectory(shaderlib)  # the shader library: every module and variant compiles, mirrors match reflection
add_subdirectory(quad-light)  # the quad light added by extension in one file; its LTC fit
add_subdirectory(rhi-reflect)  # block cursors by field path, type IDs, the variant cache
add_subdirectory(render-scene)  # glTF loading, the built-in scene, malformed files
add_subdirectory(render)  # facet-render: designs and backends render the same images
