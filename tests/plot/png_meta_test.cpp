// PNG text chunks: CRC, insertion after IHDR, round trip, corrupt input.
#include <gtest/gtest.h>

#include <cairo.h>

#include <cmath>

#include "io/atomic_file.hpp"
#include "plot/output.hpp"
#include "plot/png_meta.hpp"
#include "test_util.hpp"

namespace kneewalk::plot {
namespace {

std::string tiny_png() {
  cairo_surface_t* s = cairo_image_surface_create(CAIRO_FORMAT_RGB24, 3, 2);
  std::string png = detail::encode_png(s);
  cairo_surface_destroy(s);
  return png;
}

TEST(PngMeta, Crc32KnownValue) {
  EXPECT_EQ(png_crc32("123456789"), 0xCBF43926u);
  EXPECT_EQ(png_crc32(""), 0u);
}

TEST(PngMeta, RoundTripAsciiAndUtf8) {
  const Metadata in = {{"figure_id", "fig11"}, {"parameters", "θ₁(0)=0.2 μ=0.5"}, {"multi line", "a\nb"}};
  const std::string png = png_add_text(tiny_png(), in);
  EXPECT_EQ(png_text(png), in);
  // ASCII values in tEXt, the UTF-8 one in iTXt.
  EXPECT_NE(png.find("tEXtfigure_id"), std::string::npos);
  EXPECT_NE(png.find("iTXtparameters"), std::string::npos);
  // Chunks sit right after IHDR (8 signature + 25 IHDR bytes) and the image still decodes.
  EXPECT_EQ(png.substr(33 + 4, 4).substr(0, 1), "t");
  const testing::Pixels p(png);
  ASSERT_TRUE(p.ok());
  EXPECT_EQ(p.width(), 3);
}

TEST(PngMeta, ReadsFromFile) {
  testing::TempDir dir;
  const auto path = dir.path() / "m.png";
  io::write_file_atomic((path).string(), png_add_text(tiny_png(), {{"commit", "abc123"}}));
  EXPECT_EQ(read_png_text(path.string()).at("commit"), "abc123");
  EXPECT_THROW(read_png_text((dir.path() / "missing.png").string()), std::runtime_error);
}

TEST(PngMeta, CorruptionIsDetected) {
  std::string png = png_add_text(tiny_png(), {{"key", "value"}});
  png[png.find("value")] = 'V';  // the chunk's CRC no longer matches
  EXPECT_THROW(png_text(png), std::runtime_error);
  EXPECT_THROW(png_text("not a png"), std::runtime_error);
  EXPECT_THROW(png_text(tiny_png().substr(0, 40)), std::runtime_error);
}

TEST(PngMeta, KeywordRules) {
  EXPECT_THROW(png_add_text(tiny_png(), {{"", "v"}}), std::invalid_argument);
  EXPECT_THROW(png_add_text(tiny_png(), {{" lead", "v"}}), std::invalid_argument);
  EXPECT_THROW(png_add_text(tiny_png(), {{std::string(80, 'k'), "v"}}), std::invalid_argument);
  EXPECT_THROW(png_add_text(tiny_png(), {{"θ", "v"}}), std::invalid_argument);
  EXPECT_THROW(png_add_text("GIF89a", {{"k", "v"}}), std::invalid_argument);
}

TEST(PngMeta, PhysicalResolution) {
  const std::string png = png_add_dpi(tiny_png(), 300);
  const std::size_t at = png.find("pHYs");
  ASSERT_NE(at, std::string::npos);
  auto u32 = [&](std::size_t i) {
    return (static_cast<unsigned>(static_cast<unsigned char>(png[i])) << 24) |
           (static_cast<unsigned>(static_cast<unsigned char>(png[i + 1])) << 16) |
           (static_cast<unsigned>(static_cast<unsigned char>(png[i + 2])) << 8) |
           static_cast<unsigned>(static_cast<unsigned char>(png[i + 3]));
  };
  EXPECT_EQ(u32(at + 4), 11811u);  // 300 dpi in pixels per metre
  EXPECT_EQ(png[at + 12], 1);
  EXPECT_NO_THROW(png_text(png));  // CRC valid
}

}  // namespace
}  // namespace kneewalk::plot
