#include "GpuTest.h"

namespace facet::test {

std::string backendTestName(const ::testing::TestParamInfo<rhi::Backend>& info) {
    std::string name(rhi::backendName(info.param));
    for (char& c : name)
        if (c == '-') c = '_';
    return name;
}

void GpuTest::SetUp() {
    Result<TestDevice> device = createTestDevice(GetParam());
    ASSERT_TRUE(device.ok()) << "backend " << rhi::backendName(GetParam())
                             << " was requested but did not start: " << device.message();
    m_device = std::move(device.value());
}

void GpuTest::TearDown() {
    if (!m_device.device) return;
    Status idle = m_device->waitIdle();
    EXPECT_TRUE(idle.ok()) << idle.message();
    m_device.device.reset();  // destruction may report objects left alive
    EXPECT_EQ(m_device.problems(), "") << "the backend reported problems";
}

}  // namespace facet::test
