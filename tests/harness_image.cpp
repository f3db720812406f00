#include <gtest/gtest.h>

#include <filesystem>

#include "harness/image.hpp"

namespace oit {
namespace {

ImageRGBA8 solid(uint8_t v) { return {4, 4, std::vector<uint8_t>(64, v)}; }

TEST(ImageTest, CompareCountsPixelsOverTheThreshold) {
  ImageRGBA8 a = solid(100), b = solid(100);
  EXPECT_EQ(compare_images(a, b).max, 0.0);
  b.pixels[0] = 103;  // one pixel off by 3/255
  b.pixels[4] = 101;  // one off by 1/255
  const ImageError e = compare_images(a, b);
  EXPECT_EQ(e.pixels_over, 1u);
  EXPECT_NEAR(e.max, 3.0 / 255.0, 1e-6);
  EXPECT_DOUBLE_EQ(e.fraction_over, 1.0 / 16.0);
}

TEST(ImageTest, WritesAndReadsPngExactly) {
  ImageRGBA8 a = solid(0);
  for (size_t i = 0; i < a.pixels.size(); ++i) a.pixels[i] = uint8_t(i * 4);
  const auto path = std::filesystem::temp_directory_path() / "oitbench_image_test.png";
  write_image(a, path.string());
  EXPECT_TRUE(read_image(path.string()) == a);
  std::filesystem::remove(path);
}

TEST(ImageTest, UnwritablePathIsAnError) {
  EXPECT_THROW(write_image(solid(1), "/nonexistent-dir/x.png"), std::runtime_error);
}

}  // namespace
}  // namespace oit
