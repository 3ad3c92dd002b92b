// Asking for a backend that cannot start is an error with a message, never a silent fallback. ctest runs
// each case in an environment that removes the backend (see tests/CMakeLists.txt): FACET_EXPECT_UNAVAILABLE
// names the backend and the text its error must contain.
#include <gtest/gtest.h>

#include <cstdlib>

#include "GpuHarness.h"

namespace facet::test {
namespace {

TEST(UnavailableBackend, CreationFailsWithAMessage) {
    const char* backendEnv = std::getenv("FACET_EXPECT_UNAVAILABLE");
    const char* textEnv = std::getenv("FACET_EXPECT_MESSAGE");
    ASSERT_TRUE(backendEnv && textEnv) << "run through ctest: it sets FACET_EXPECT_UNAVAILABLE and FACET_EXPECT_MESSAGE";
    rhi::Backend backend;
    ASSERT_TRUE(rhi::parseBackend(backendEnv, backend)) << backendEnv;
    rhi::DeviceDesc desc;
    desc.backend = backend;
    desc.validation = std::getenv("FACET_EXPECT_VALIDATION") != nullptr;
    auto device = rhi::createDevice(desc);
    ASSERT_FALSE(device.ok()) << "the device was created although the backend was removed";
    EXPECT_NE(device.message().find(textEnv), std::string::npos) << "message: " << device.message();
    EXPECT_NE(device.message().find(std::string(rhi::backendName(backend))), std::string::npos)
        << "the message should name the backend: " << device.message();
}

}  // namespace
}  // namespace facet::test
