// Whole pipeline against golden frames: synthetic walk -> renderer -> H.264 -> decoded frame.
// KNEEWALK_UPDATE_GOLDEN=1 rewrites the goldens instead of comparing (do it on purpose only,
// then look at the new PNGs before committing them).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <string>

#include "plot/image_compare.hpp"
#include "synthetic_walk.hpp"
#include "video/probe.hpp"
#include "video/walk_video.hpp"

namespace kneewalk::video {
namespace {

namespace fs = std::filesystem;

constexpr int kWidth = 320, kHeight = 180, kFps = 30, kFrame = 45;
// Tolerance: video coding and font or rasteriser updates move edges by a pixel and colours by
// a few levels; a wrong pose, colour, camera or layout changes far more than this.
constexpr int kChannelThreshold = 32;  // per channel, 0-255
constexpr double kMaxDifferingFraction = 0.01;
constexpr double kMaxMeanAbsDiff = 1.5;

bool updating() {
  const char* v = std::getenv("KNEEWALK_UPDATE_GOLDEN");
  return v && std::string(v) == "1";
}

bool within_tolerance(const plot::ImageDiff& d) {
  return d.same_size && d.differing_fraction <= kMaxDifferingFraction && d.mean_abs_diff <= kMaxMeanAbsDiff;
}

// Renders 2 s of walking, decodes frame kFrame and returns where it was written as PNG.
std::string render_and_decode(VideoOptions::View view, const std::string& name, int frame) {
  const fs::path out_dir = KNEEWALK_VIDEO_TEST_OUT;
  fs::create_directories(out_dir);
  VideoOptions opt;
  opt.out = (out_dir / (name + ".mp4")).string();
  opt.width = kWidth;
  opt.height = kHeight;
  opt.fps = kFps;
  opt.view = view;
  render_walk_video(testing::synthetic_walk(2.0, kFps), opt);
  const VideoInfo info = probe(opt.out);
  EXPECT_EQ(info.frames, 2 * kFps);
  EXPECT_EQ(info.width, kWidth);
  EXPECT_EQ(info.height, kHeight);
  const std::string png = (out_dir / (name + "_frame" + std::to_string(frame) + ".png")).string();
  write_png(png, decode_frame_rgb(opt.out, frame));
  return png;
}

void check_against_golden(VideoOptions::View view, const std::string& name) {
  const std::string actual = render_and_decode(view, name, kFrame);
  const std::string golden = std::string(KNEEWALK_GOLDEN_DIR) + "/" + name + ".png";
  if (updating()) {
    fs::create_directories(KNEEWALK_GOLDEN_DIR);
    fs::copy_file(actual, golden, fs::copy_options::overwrite_existing);
    GTEST_SKIP() << "golden rewritten: " << golden;
  }
  ASSERT_TRUE(fs::exists(golden)) << "missing golden " << golden << " (create it with KNEEWALK_UPDATE_GOLDEN=1)";
  const std::string diff = fs::path(actual).replace_extension(".diff.png").string();
  fs::remove(diff);  // a diff left by an earlier failure would mislead
  const plot::ImageDiff d = plot::compare_png(actual, golden, kChannelThreshold);
  if (!within_tolerance(d)) {
    plot::compare_png(actual, golden, kChannelThreshold, diff);
    ADD_FAILURE() << std::setprecision(3) << name << " frame " << kFrame << " differs from " << golden << ": "
                  << d.differing_pixels << " pixels (" << 100 * d.differing_fraction << "%) beyond "
                  << kChannelThreshold << " levels, mean |diff| " << d.mean_abs_diff << "\n  actual: " << actual
                  << "\n  diff:   " << diff;
  }
}

TEST(Golden, SideView2D) { check_against_golden(VideoOptions::TwoD, "walk_2d"); }
TEST(Golden, ShadedView3D) { check_against_golden(VideoOptions::ThreeD, "walk_3d"); }

// The tolerance must be tight enough to notice motion: a frame a third of a second away fails.
TEST(Golden, ToleranceRejectsADifferentFrame) {
  if (updating()) GTEST_SKIP() << "goldens are being rewritten";
  for (auto [view, name] : {std::pair{VideoOptions::TwoD, "walk_2d"}, std::pair{VideoOptions::ThreeD, "walk_3d"}}) {
    const std::string golden = std::string(KNEEWALK_GOLDEN_DIR) + "/" + name + ".png";
    ASSERT_TRUE(fs::exists(golden)) << golden;
    const std::string other = render_and_decode(view, std::string(name) + "_other", kFrame - 10);
    EXPECT_FALSE(within_tolerance(plot::compare_png(other, golden, kChannelThreshold))) << name;
  }
}

}  // namespace
}  // namespace kneewalk::video
