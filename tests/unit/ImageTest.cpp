// Image comparison with tolerances, and PNG files.
#include <gtest/gtest.h>

#include <filesystem>

#include "facet/common/Image.h"

namespace facet {
namespace {

Image solid(uint32_t w, uint32_t h, uint8_t v) { return Image{w, h, std::vector<uint8_t>(size_t(w) * h * 4, v)}; }

TEST(ImageCompare, ToleranceCountsPixelsBeyondTheChannelLimit) {
    Image a = solid(100, 10, 100), b = a;
    b.pixels[0] = 101;  // within 1: not a differing pixel
    ImageTolerance tol{1, 0.001};
    ImageComparison same = compareImages(a, b, tol);
    EXPECT_TRUE(same.passes(tol));
    EXPECT_EQ(same.differingPixels, 0u);
    EXPECT_EQ(same.largestChannelDifference, 1);

    b.pixels[4] = 110;  // one pixel of 1000 differs: exactly 0.1% passes
    ImageComparison one = compareImages(a, b, tol);
    EXPECT_EQ(one.differingPixels, 1u);
    EXPECT_TRUE(one.passes(tol));
    b.pixels[8] = 90;  // two of 1000 fail
    ImageComparison two = compareImages(a, b, tol);
    EXPECT_FALSE(two.passes(tol));
    EXPECT_NE(two.summary().find("2 of 1000 pixels"), std::string::npos) << two.summary();
    EXPECT_EQ(two.difference.pixel(1, 0)[0], 255);  // marked red
    EXPECT_EQ(two.difference.pixel(1, 0)[1], 0);
}

TEST(ImageCompare, DifferentSizesNeverPass) {
    ImageComparison cmp = compareImages(solid(2, 2, 0), solid(2, 3, 0), {});
    EXPECT_FALSE(cmp.passes({}));
    EXPECT_EQ(cmp.summary(), "image sizes differ");
}

TEST(Png, RoundTrips) {
    Image image = solid(3, 2, 0);
    for (size_t i = 0; i < image.pixels.size(); ++i) image.pixels[i] = uint8_t(i * 10);
    std::string path = (std::filesystem::temp_directory_path() / "facet-png-roundtrip.png").string();
    ASSERT_TRUE(writePng(path, image).ok());
    Result<Image> back = readPng(path);
    ASSERT_TRUE(back.ok()) << back.message();
    EXPECT_EQ(back.value().pixels, image.pixels);
    std::filesystem::remove(path);
    EXPECT_FALSE(readPng(path).ok());
    EXPECT_FALSE(writePng(path, Image{}).ok());
}

}  // namespace
}  // namespace facet
