#pragma once
// gtest fixtures for GPU tests that run once per requested backend. A backend that cannot create its device
// fails the test (it is never skipped), and any warning or error from the validation layer or GL debug
// output fails it too.
#include <gtest/gtest.h>

#include "GpuHarness.h"

namespace facet::rhi {
/// gtest prints test parameters with this: "vulkan" rather than a byte dump.
inline void PrintTo(Backend backend, std::ostream* out) { *out << backendName(backend); }
}  // namespace facet::rhi

namespace facet::test {

/// Test-name suffix for a backend ("gl-egl" -> "gl_egl": gtest names allow no '-').
std::string backendTestName(const ::testing::TestParamInfo<rhi::Backend>& info);

class GpuTest : public ::testing::TestWithParam<rhi::Backend> {
protected:
    void SetUp() override;
    void TearDown() override;
    rhi::Device& device() { return *m_device.device; }
    TestDevice m_device;
};

}  // namespace facet::test

/// Instantiates a GpuTest-derived fixture for every requested backend.
#define FACET_GPU_TEST_SUITE(Fixture)                                                                  \
    INSTANTIATE_TEST_SUITE_P(Backends, Fixture, ::testing::ValuesIn(::facet::test::requestedBackends()), \
                             ::facet::test::backendTestName)

/// ASSERT on a Result/Status, printing its message.
#define FACET_ASSERT_OK(expr)                                  \
    do {                                                       \
        auto&& facetResult_ = (expr);                          \
        ASSERT_TRUE(facetResult_.ok()) << facetResult_.message(); \
    } while (0)
