// The CPU mip chain: level sizes down to 1x1 (odd sizes floor, as GL and Vulkan size their levels), box
// averages in the stored values for data maps and in linear light for sRGB images, alpha always linear.
#include <gtest/gtest.h>

#include <array>

#include "facet/render/MipChain.h"

namespace facet::render {
namespace {

ImageData solid(uint32_t width, uint32_t height, std::array<uint8_t, 4> texel, bool srgb) {
    ImageData image;
    image.width = width;
    image.height = height;
    image.srgb = srgb;
    for (uint32_t i = 0; i < width * height; ++i) image.rgba8.insert(image.rgba8.end(), texel.begin(), texel.end());
    return image;
}

TEST(MipChain, LevelCountsFollowTheLargerSide) {
    EXPECT_EQ(mipLevelCount(1, 1), 1u);
    EXPECT_EQ(mipLevelCount(2, 1), 2u);
    EXPECT_EQ(mipLevelCount(256, 256), 9u);
    EXPECT_EQ(mipLevelCount(5, 3), 3u);
    EXPECT_EQ(mipLevelCount(1, 1000), 10u);
}

TEST(MipChain, LevelSizesHalveAndFloorToOne) {
    const std::vector<MipLevel> chain = buildMipChain(solid(5, 3, {1, 2, 3, 4}, false));
    ASSERT_EQ(chain.size(), 2u);
    EXPECT_EQ(chain[0].width, 2u);
    EXPECT_EQ(chain[0].height, 1u);
    EXPECT_EQ(chain[1].width, 1u);
    EXPECT_EQ(chain[1].height, 1u);
    for (const MipLevel& level : chain) {
        ASSERT_EQ(level.rgba8.size(), size_t(level.width) * level.height * 4);
        EXPECT_EQ(level.rgba8[0], 1);
        EXPECT_EQ(level.rgba8[3], 4);
    }
    EXPECT_TRUE(buildMipChain(solid(1, 1, {9, 9, 9, 9}, true)).empty());
}

// A 2x2 of black and white texels in a checker: one texel of level 1.
ImageData checker(bool srgb) {
    ImageData image;
    image.width = image.height = 2;
    image.srgb = srgb;
    image.rgba8 = {0, 0, 0, 0, 255, 255, 255, 255, 255, 255, 255, 255, 0, 0, 0, 0};
    return image;
}

TEST(MipChain, DataMapsAverageTheStoredValues) {
    const std::vector<MipLevel> chain = buildMipChain(checker(false));
    ASSERT_EQ(chain.size(), 1u);
    EXPECT_EQ(chain[0].rgba8, (std::vector<uint8_t>{128, 128, 128, 128}));
}

TEST(MipChain, SrgbImagesAverageInLinearLightAndAlphaStaysLinear) {
    const std::vector<MipLevel> chain = buildMipChain(checker(true));
    ASSERT_EQ(chain.size(), 1u);
    // Linear 0.5 encodes to sRGB 0.7354 = 187.5 / 255; alpha averages its codes.
    EXPECT_EQ(chain[0].rgba8, (std::vector<uint8_t>{188, 188, 188, 128}));
}

TEST(MipChain, EachTexelAveragesItsOwnTwoByTwo) {
    ImageData image;
    image.width = 4;
    image.height = 2;
    image.srgb = false;
    // Left half 0, right half 200 (red channel); level 1 is 2x1: 0 and 200.
    for (uint32_t y = 0; y < 2; ++y)
        for (uint32_t x = 0; x < 4; ++x) image.rgba8.insert(image.rgba8.end(), {uint8_t(x < 2 ? 0 : 200), 0, 0, 255});
    const std::vector<MipLevel> chain = buildMipChain(image);
    ASSERT_EQ(chain.size(), 2u);
    EXPECT_EQ(chain[0].rgba8, (std::vector<uint8_t>{0, 0, 0, 255, 200, 0, 0, 255}));
    EXPECT_EQ(chain[1].rgba8, (std::vector<uint8_t>{100, 0, 0, 255}));
}

TEST(MipChain, AMalformedImageGetsNoLevels) {
    ImageData image = solid(4, 4, {1, 1, 1, 1}, false);
    image.rgba8.resize(10);
    EXPECT_TRUE(buildMipChain(image).empty());
}

}  // namespace
}  // namespace facet::render
