// Surface textures (sim/texture.hpp): tiles are seamless and periodic in metres, far-away sampling returns
// the mean (no shimmer), each procedural kind really has a pattern, contrast 0 is flat, seeds vary it,
// images load through cv::imread and a missing image falls back to the flat colour.
#include <gtest/gtest.h>

#include <cstdio>
#include <opencv2/imgcodecs.hpp>

#include "sim/texture.hpp"

namespace {

using namespace ers::sim;
using ers::sim::detail::TextureTile;

Material material(TextureKind kind, std::uint32_t seed = 1) {
    Material m;
    m.texture = kind;
    m.colour = {0.7f, 0.5f, 0.3f};
    m.second_colour = {0.2f, 0.2f, 0.25f};
    m.scale_m = 0.4f;
    m.contrast = 1.0f;
    m.seed = seed;
    return m;
}

cv::Scalar stddev_of(const cv::Mat& img) {
    cv::Scalar mean, sd;
    cv::meanStdDev(img, mean, sd);
    return sd;
}

const TextureKind kProcedural[] = {TextureKind::Bricks, TextureKind::Tiles,    TextureKind::Wood,
                                   TextureKind::Carpet, TextureKind::Concrete, TextureKind::Plaster,
                                   TextureKind::Noise};

TEST(Texture, EveryProceduralKindHasAPatternAndFlatHasNone) {
    for (TextureKind kind : kProcedural) {
        const cv::Mat img = detail::texture_preview(material(kind));
        EXPECT_GT(stddev_of(img)[1], 2.0) << "kind " << static_cast<int>(kind);
    }
    EXPECT_EQ(stddev_of(detail::texture_preview(material(TextureKind::Flat)))[1], 0.0);
    Material flat = material(TextureKind::Bricks);
    flat.contrast = 0.0f;
    EXPECT_EQ(stddev_of(detail::texture_preview(flat))[1], 0.0);
}

TEST(Texture, TilesRepeatEveryScaleMetres) {
    for (TextureKind kind : kProcedural) {
        const TextureTile tile(material(kind));
        for (float u : {0.013f, 0.21f, -0.37f})
            for (float v : {0.05f, 0.33f})
                EXPECT_EQ(tile.sample(u, v, 0.0f), tile.sample(u + 0.4f, v - 0.8f, 0.0f));
    }
}

TEST(Texture, FarAwaySamplingReturnsTheMeanColour) {
    const TextureTile tile(material(TextureKind::Bricks));
    // A pixel footprint of a whole tile or more: the coarsest level, the same value anywhere.
    EXPECT_EQ(tile.sample(0.01f, 0.02f, 1.0f), tile.mean());
    EXPECT_EQ(tile.sample(0.17f, 0.29f, 1.0f), tile.mean());
    EXPECT_NE(tile.sample(0.01f, 0.02f, 0.0f), tile.sample(0.2f, 0.15f, 0.0f));
}

TEST(Texture, SeedsGiveDifferentPatterns) {
    const cv::Mat a = detail::texture_preview(material(TextureKind::Noise, 1));
    const cv::Mat b = detail::texture_preview(material(TextureKind::Noise, 2));
    EXPECT_GT(cv::norm(a, b, cv::NORM_L1), 1000.0);
    EXPECT_EQ(cv::norm(a, detail::texture_preview(material(TextureKind::Noise, 1)), cv::NORM_L1), 0.0);
}

TEST(Texture, ImageFilesAreTiledAndMissingOnesFallBack) {
    cv::Mat img(32, 32, CV_8UC3, cv::Scalar(0, 0, 255));
    img(cv::Rect(0, 0, 16, 32)).setTo(cv::Scalar(255, 0, 0));
    const std::string path = std::string(ERS_TEST_BINARY_DIR) + "/test_texture_image.png";
    ASSERT_TRUE(cv::imwrite(path, img));
    Material m = material(TextureKind::Image);
    m.image_path = path;
    const TextureTile tile(m);
    EXPECT_TRUE(tile.loaded());
    EXPECT_EQ(tile.sample(0.05f, 0.2f, 0.0f) & 0xff, 255u);          // left half blue
    EXPECT_EQ((tile.sample(0.35f, 0.2f, 0.0f) >> 16) & 0xff, 255u);  // right half red
    std::remove(path.c_str());

    m.image_path = "/nonexistent/texture.png";
    const TextureTile missing(m);
    EXPECT_FALSE(missing.loaded());
    EXPECT_EQ(missing.sample(0.1f, 0.1f, 0.0f), missing.sample(0.3f, 0.2f, 0.0f));
}

}  // namespace
