// compare_png: the golden-image helper other tests rely on.
#include <gtest/gtest.h>

#include <cairo.h>

#include "demo_figure.hpp"
#include "io/atomic_file.hpp"
#include "plot/image_compare.hpp"
#include "plot/output.hpp"
#include "test_util.hpp"

namespace kneewalk::plot {
namespace {

using testing::TempDir;

// A white w x h PNG, optionally with a grey square of `side` pixels at (10, 10).
std::string write_png(const std::filesystem::path& path, int w, int h, int side = 0, double grey = 0.0) {
  cairo_surface_t* s = cairo_image_surface_create(CAIRO_FORMAT_RGB24, w, h);
  cairo_t* cr = cairo_create(s);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  if (side > 0) {
    cairo_set_source_rgb(cr, grey, grey, grey);
    cairo_rectangle(cr, 10, 10, side, side);
    cairo_fill(cr);
  }
  cairo_destroy(cr);
  io::write_file_atomic((path).string(), detail::encode_png(s));
  cairo_surface_destroy(s);
  return path.string();
}

TEST(ImageCompare, IdenticalImagesAgree) {
  TempDir dir;
  const std::string a = write_png(dir.path() / "a.png", 100, 100, 10);
  const std::string b = write_png(dir.path() / "b.png", 100, 100, 10);
  const ImageDiff d = compare_png(a, b);
  EXPECT_TRUE(d.same_size);
  EXPECT_EQ(d.differing_fraction, 0.0);
  EXPECT_EQ(d.mean_abs_diff, 0.0);
  EXPECT_EQ(d.width, 100);
  EXPECT_EQ(d.height, 100);
}

TEST(ImageCompare, ModifiedCopyDiffersAndDiffImageShowsWhere) {
  TempDir dir;
  const std::string a = write_png(dir.path() / "a.png", 100, 100);
  const std::string b = write_png(dir.path() / "b.png", 100, 100, 10);  // 100 black pixels
  const auto diff = dir.path() / "diff.png";
  const ImageDiff d = compare_png(a, b, 16, diff.string());
  EXPECT_TRUE(d.same_size);
  EXPECT_EQ(d.differing_pixels, 100);
  EXPECT_DOUBLE_EQ(d.differing_fraction, 0.01);
  EXPECT_DOUBLE_EQ(d.mean_abs_diff, 100 * 3 * 255.0 / (4 * 100 * 100));  // R, G, B of 100 pixels
  ASSERT_TRUE(std::filesystem::exists(diff));
  const testing::Pixels p(testing::read_file(diff));
  ASSERT_TRUE(p.ok());
  EXPECT_EQ(p.at(15, 15), (testing::Rgb{255, 0, 0}));
  const testing::Rgb faded = p.at(50, 50);
  EXPECT_EQ(faded.r, faded.g);  // grey, not red
  EXPECT_GT(faded.r, 200);
}

TEST(ImageCompare, ThresholdIgnoresSmallChanges) {
  TempDir dir;
  const std::string a = write_png(dir.path() / "a.png", 50, 50, 10, 1.0 - 10 / 255.0);
  const std::string b = write_png(dir.path() / "b.png", 50, 50);
  const ImageDiff d = compare_png(a, b, 16);
  EXPECT_EQ(d.differing_fraction, 0.0);
  EXPECT_GT(d.mean_abs_diff, 0.0);
  EXPECT_GT(compare_png(a, b, 5).differing_fraction, 0.0);
}

TEST(ImageCompare, SizeMismatchIsReported) {
  TempDir dir;
  const std::string a = write_png(dir.path() / "a.png", 50, 40);
  const std::string b = write_png(dir.path() / "b.png", 40, 50);
  const ImageDiff d = compare_png(a, b, 16, (dir.path() / "diff.png").string());
  EXPECT_FALSE(d.same_size);
  EXPECT_EQ(d.differing_fraction, 1.0);
  EXPECT_EQ(d.width_b, 40);
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "diff.png"));
}

TEST(ImageCompare, UnreadableFileThrowsNamingIt) {
  TempDir dir;
  const std::string a = write_png(dir.path() / "a.png", 10, 10);
  const std::string missing = (dir.path() / "missing.png").string();
  try {
    compare_png(a, missing);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(missing), std::string::npos) << e.what();
  }
}

TEST(ImageCompare, RenderedFigureMatchesItself) {
  TempDir dir;
  const Figure fig = demo::make_figure();
  fig.save(dir.path() / "a.png");
  fig.save(dir.path() / "b.png");
  const ImageDiff d = compare_png((dir.path() / "a.png").string(), (dir.path() / "b.png").string());
  EXPECT_TRUE(d.same_size);
  EXPECT_EQ(d.differing_fraction, 0.0);
}

}  // namespace
}  // namespace kneewalk::plot
