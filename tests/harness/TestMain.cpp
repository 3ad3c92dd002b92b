// main() of every test executable. It fixes the environment the drivers read before anything starts them, so
// a plain run of a test binary behaves like a ctest run: lavapipe and llvmpipe even on a machine with a GPU,
// Mesa's shader cache inside the build tree (platform.md pitfalls 1 and 5). Variables already set win, which
// is how the unavailable-backend tests remove a backend.
#include <gtest/gtest.h>

#include <dlfcn.h>

#include <cstdlib>

namespace {

void applyTestEnvironment() {
    setenv("LIBGL_ALWAYS_SOFTWARE", "1", 0);
    setenv("VK_DRIVER_FILES", "/usr/share/vulkan/icd.d/lvp_icd.x86_64.json", 0);
    setenv("MESA_SHADER_CACHE_DIR", FACET_BUILD_DIR "/mesa-shader-cache", 0);
    setenv("FACET_TEST_OUTPUT", FACET_BUILD_DIR "/test-output", 0);
}

/// Keeps the drivers the loaders dlopen resident after they dlclose them: LeakSanitizer can then name the
/// library a leak came from, and the suppressions below match. (A driver unloaded before exit leaves its
/// leaks as "<unknown module>" frames that nothing can suppress; platform.md pitfall 4.)
void pinDrivers() {
    for (const char* library : {"libvulkan_lvp.so", "libVkLayer_khronos_validation.so", "libEGL_mesa.so.0",
                                "/usr/lib/x86_64-linux-gnu/dri/swrast_dri.so"})
        dlopen(library, RTLD_NOW | RTLD_NODELETE);  // a missing library is the drivers' business, not ours
}

}  // namespace

// Leaks inside Mesa's drivers, LLVM and the Vulkan loader and layer (libraries dlclose'd at exit), not
// Facet's: LeakSanitizer, alone or inside AddressSanitizer, reads these from the executable itself.
extern "C" const char* __lsan_default_suppressions() {
    return "leak:libvulkan_lvp.so\n"
           "leak:swrast_dri.so\n"
           "leak:libgallium\n"
           "leak:libOSMesa.so\n"
           "leak:libLLVM-15.so\n"
           "leak:libEGL_mesa.so\n"
           "leak:libglapi.so\n"
           "leak:libGLX_mesa.so\n"
           "leak:libEGL.so\n"
           "leak:libvulkan.so\n"
           "leak:libVkLayer_khronos_validation.so\n";
}

int main(int argc, char** argv) {
    applyTestEnvironment();
    pinDrivers();
    ::testing::InitGoogleTest(&argc, argv);
    return RUN_ALL_TESTS();
}
