// The benchmark plot writer: a PNG of the requested size with bars in the series' colors.
#include <gtest/gtest.h>

#include <cmath>

#include "TestFiles.h"
#include "facet/bench/Plot.h"
#include "facet/common/Image.h"

namespace facet::render {
namespace {

size_t countPixels(const Image& image, bool (*match)(const uint8_t*)) {
    size_t n = 0;
    for (uint32_t y = 0; y < image.height; ++y)
        for (uint32_t x = 0; x < image.width; ++x) n += match(image.pixel(x, y)) ? 1 : 0;
    return n;
}

bench::BarChart sampleChart(bool logScale) {
    bench::BarChart chart;
    chart.title = "Frame time per design";
    chart.yLabel = "microseconds per draw";
    chart.groups = {"100 draws", "1000 draws", "10000 draws"};
    chart.series = {{"blocks", {3.1, 2.9, 2.8}}, {"uber", {4.0, 3.5, 3.2}}, {"preprocessor", {6.0, 9.0, 12.0}}};
    if (logScale) chart.series[2].values = {12.0, 30.0, 250.0};  // spans decades, as log charts do
    chart.logScale = logScale;
    return chart;
}

TEST(BarChartPng, WritesTheRequestedSizeWithBarsAndText) {
    for (bool logScale : {false, true}) {
        std::string path = scratchDir() + (logScale ? "/chart-log.png" : "/chart.png");
        Status status = bench::writeBarChartPng(path, sampleChart(logScale), 900, 500);
        ASSERT_TRUE(status.ok()) << status.message();
        auto image = readPng(path);
        ASSERT_TRUE(image.ok()) << image.message();
        EXPECT_EQ(image->width, 900u);
        EXPECT_EQ(image->height, 500u);
        size_t blue = countPixels(*image, [](const uint8_t* p) { return p[0] == 31 && p[1] == 119 && p[2] == 180; });
        size_t orange = countPixels(*image, [](const uint8_t* p) { return p[0] == 255 && p[1] == 127 && p[2] == 14; });
        size_t ink = countPixels(*image, [](const uint8_t* p) { return p[0] == 30 && p[1] == 30 && p[2] == 30; });
        EXPECT_GT(blue, 2000u) << "the first series' bars are missing";
        EXPECT_GT(orange, 2000u) << "the second series' bars are missing";
        EXPECT_GT(ink, 1500u) << "axes and text are missing";
    }
}

TEST(BarChartPng, DefaultSizeAndErrors) {
    std::string path = scratchDir() + "/chart-default.png";
    ASSERT_TRUE(bench::writeBarChartPng(path, sampleChart(false)).ok());
    auto image = readPng(path);
    ASSERT_TRUE(image.ok());
    EXPECT_EQ(image->width, 1200u);
    EXPECT_EQ(image->height, 700u);
    EXPECT_FALSE(bench::writeBarChartPng(path, bench::BarChart{}).ok());
    EXPECT_FALSE(bench::writeBarChartPng(path, sampleChart(false), 10, 10).ok());
    Status unwritable = bench::writeBarChartPng("/nonexistent-dir/chart.png", sampleChart(false));
    EXPECT_FALSE(unwritable.ok());
    // Missing and non-finite values draw no bar but are not errors.
    bench::BarChart sparse = sampleChart(true);
    sparse.series[0].values = {std::nan(""), -1.0};
    EXPECT_TRUE(bench::writeBarChartPng(path, sparse).ok());
}

}  // namespace
}  // namespace facet::render
