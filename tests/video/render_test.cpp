// The frame renderers and what they derive from the sequence: camera path, footprints, feet.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <string>
#include <numeric>
#include <vector>

#include "expect.hpp"
#include "synthetic_walk.hpp"
#include "test_dir.hpp"
#include "video/frame2d.hpp"
#include "video/frame3d.hpp"
#include "video/probe.hpp"
#include "video/track.hpp"
#include "video/walk_video.hpp"
#include "what_of.hpp"

namespace kneewalk::video {
namespace {

using testing::synthetic_walk;
using testing::TempDir;

using test_support::what_of;

TEST(Track, FootprintsAreTheSupportContactAtEachNewStep) {
  const auto s = synthetic_walk(3.0, 30.0);
  const auto prints = footprints(s);
  ASSERT_EQ(prints.size(), 5u);  // steps 0..4 in 3 s of 0.7 s steps
  for (std::size_t i = 0; i < prints.size(); ++i) {
    EXPECT_EQ(prints[i].step, int(i));
    const auto& first = s[prints[i].first_sample].pose;
    EXPECT_EQ(first.step, int(i));
    EXPECT_TRUE(prints[i].first_sample == 0 || s[prints[i].first_sample - 1].pose.step == int(i) - 1);
    EXPECT_DOUBLE_EQ(prints[i].x, first.legs[0].foot_centre.x);
    if (i > 0) {
      EXPECT_NEAR(prints[i].x - prints[i - 1].x, 0.497, 0.03);  // one stride
    }
  }
}

TEST(Track, CameraIsExactForUniformMotionUpToTheEnds) {
  auto s = synthetic_walk(2.0, 30.0);
  for (auto& a : s) a.pose.legs[0].hip.x = 0.3 + 0.7 * a.pose.t;
  const auto cam = follow_camera(s);
  for (std::size_t k = 0; k < s.size(); ++k) EXPECT_NEAR(cam[k], s[k].pose.legs[0].hip.x, 1e-9);
}

TEST(Track, CameraGlidesWithoutLagAndIgnoresTheFrameRate) {
  const auto s30 = synthetic_walk(6.0, 30.0), s60 = synthetic_walk(6.0, 60.0);
  const auto c30 = follow_camera(s30), c60 = follow_camera(s60);
  for (std::size_t k = 0; k < s30.size(); ++k) EXPECT_NEAR(c30[k], c60[2 * k], 0.005) << k;

  // Hip speed surges with every step; the camera's barely varies, and it stays on the walker.
  auto speed_spread = [&](auto x) {
    std::vector<double> v;
    for (std::size_t k = 31; k + 31 < s60.size(); ++k) v.push_back((x(k + 1) - x(k - 1)) * 30.0);
    const double mean = std::accumulate(v.begin(), v.end(), 0.0) / v.size();
    double var = 0;
    for (double e : v) var += (e - mean) * (e - mean);
    return std::sqrt(var / v.size());
  };
  const double hip_spread = speed_spread([&](std::size_t k) { return s60[k].pose.legs[0].hip.x; });
  const double cam_spread = speed_spread([&](std::size_t k) { return c60[k]; });
  EXPECT_LT(cam_spread, 0.2 * hip_spread);
  double lag = 0;
  for (std::size_t k = 60; k + 60 < s60.size(); ++k) lag += c60[k] - s60[k].pose.legs[0].hip.x;
  EXPECT_LT(std::abs(lag / (s60.size() - 120)), 0.02);
}

// One still pose: a lone leg with its foot centre at (0, 0.5) and the given shank angle.
std::vector<AnimationSample> lone_leg(double shank_angle) {
  AnimationSample a;
  LegPose leg;
  leg.foot_radius = 0.5;
  leg.shank_angle = shank_angle;
  leg.foot_centre = {0.0, 0.5};
  leg.knee = {0.2 * std::sin(shank_angle), 0.5 + 0.2 * std::cos(shank_angle)};
  leg.hip = {leg.knee.x, leg.knee.z + 0.3};
  leg.support = true;
  a.pose.legs = {leg, leg};
  return {a};
}

TEST(Renderer2D, FootArcFacesAwayFromTheKnee) {
  for (double angle : {0.0, 0.5, -0.4}) {
    Renderer2D r(lone_leg(angle), 640, 360);
    std::vector<std::uint8_t> px(640 * 360 * 4);
    r.render(0, px.data(), 640 * 4);
    auto rgb_at = [&](Vec2 w) {
      const auto p = r.to_pixel(0, w);
      const std::uint8_t* c = &px[(std::size_t(std::lround(p[1])) * 640 + std::lround(p[0])) * 4];
      return std::array<int, 3>{c[0], c[1], c[2]};
    };
    auto sky_beside = [&](Vec2 w) { return rgb_at({w.x + 1.2, w.z}); };  // same row, nothing drawn
    const Vec2 knee_dir{std::sin(angle), std::cos(angle)}, across{std::cos(angle), -std::sin(angle)};
    auto at = [&](double along_knee, double sideways) {
      return Vec2{knee_dir.x * along_knee + across.x * sideways, 0.5 + knee_dir.z * along_knee + across.z * sideways};
    };
    const Vec2 in_arc = at(-0.3, 0.25), past_flat_side = at(0.12, 0.3);
    EXPECT_NE(rgb_at(in_arc), sky_beside(in_arc)) << angle;
    EXPECT_EQ(rgb_at(past_flat_side), sky_beside(past_flat_side)) << angle;
  }
}

TEST(Renderer2D, DrawsTheSameFrameTheSameWay) {
  const auto s = synthetic_walk(1.0, 30.0);
  Renderer2D r(s, 320, 180);
  std::vector<std::uint8_t> a(320 * 180 * 4), b(a.size()), c(a.size());
  r.render(10, a.data(), 320 * 4);
  r.render(20, c.data(), 320 * 4);
  r.render(10, b.data(), 320 * 4);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  EXPECT_CONTAINS(what_of([&] { r.render(30, a.data(), 320 * 4); }), "frame 30");
  EXPECT_CONTAINS(what_of([] { Renderer2D({}, 320, 180); }), "empty");
}

TEST(Renderer3D, EachLegKeepsItsSideAsRolesSwap) {
  for (int step = 0; step < 4; ++step) {
    EXPECT_EQ(Renderer3D::leg_y(1, step), Renderer3D::leg_y(0, step + 1));  // swing becomes support
    EXPECT_EQ(std::abs(Renderer3D::leg_y(0, step) - Renderer3D::leg_y(1, step)), 2 * Renderer3D::kLegOffset);
  }
}

TEST(Renderer3D, DrawsTheSameFrameTheSameWay) {
  const auto s = synthetic_walk(1.0, 30.0);
  Renderer3D r(s, 160, 90);
  std::vector<std::uint8_t> a(160 * 90 * 4), b(a.size()), c(a.size());
  r.render(5, a.data(), 160 * 4);
  r.render(25, c.data(), 160 * 4);
  r.render(5, b.data(), 160 * 4);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  EXPECT_CONTAINS(what_of([&] { r.render(99, a.data(), 160 * 4); }), "frame 99");
  EXPECT_CONTAINS(what_of([&] { Renderer3D(s, 160, 90, 7); }), "supersample 7");
}

// Anti-aliasing quality against a supersample-4 rendering of the same frames (over the whole
// frame, Whole mode), in dB: all pixels, and the pixels on geometric edges only (where that
// reference and a one-sample-per-pixel frame differ by more than 24 levels).
struct AaError {
  double all_db, edges_db;
};
AaError aa_error(int supersample, Supersampling mode) {
  constexpr int kW = 320, kH = 180;
  const auto s = synthetic_walk(2.0, 30.0);
  Renderer3D reference(s, kW, kH, 4, Supersampling::Whole), one(s, kW, kH, 1), tested(s, kW, kH, supersample, mode);
  std::vector<std::uint8_t> ref(kW * kH * 4), plain(ref.size()), got(ref.size());
  double sse_all = 0, sse_edges = 0, n_all = 0, n_edges = 0;
  for (int k : {10, 30, 50}) {
    reference.render(k, ref.data(), kW * 4);
    one.render(k, plain.data(), kW * 4);
    tested.render(k, got.data(), kW * 4);
    for (int p = 0; p < kW * kH; ++p) {
      int edge = 0;
      double sse = 0;
      for (int c = 0; c < 3; ++c) {
        edge = std::max(edge, std::abs(int(plain[4 * p + c]) - int(ref[4 * p + c])));
        const double d = double(got[4 * p + c]) - double(ref[4 * p + c]);
        sse += d * d;
      }
      sse_all += sse, n_all += 3;
      if (edge > 24) sse_edges += sse, n_edges += 3;
    }
  }
  auto db = [](double sse, double n) { return 10 * std::log10(255.0 * 255.0 * n / sse); };
  return {db(sse_all, n_all), db(sse_edges, n_edges)};
}

// Edges mode supersamples the walker and footprints only, yet anti-aliases at least as well as
// supersampling the whole frame (measured at 320x180, dB vs supersample 4: whole frame
// Whole 2 40.75, Edges 2 41.80, one sample 33.62; edge pixels 24.67, 25.15, 17.16).
TEST(Renderer3D, EdgesModeAntiAliasesAsWellAsWholeFrameSupersampling) {
  const AaError whole = aa_error(2, Supersampling::Whole), edges = aa_error(2, Supersampling::Edges),
                none = aa_error(1, Supersampling::Edges);
  EXPECT_GE(edges.all_db, whole.all_db - 0.25);
  EXPECT_GE(edges.edges_db, whole.edges_db - 0.25);
  EXPECT_GE(edges.edges_db, none.edges_db + 4.0);  // the edges really are anti-aliased
  std::printf("dB vs supersample 4 (all, edges): Whole 2 %.2f %.2f, Edges 2 %.2f %.2f, 1 %.2f %.2f\n", whole.all_db,
              whole.edges_db, edges.all_db, edges.edges_db, none.all_db, none.edges_db);
}

// Edges mode differs from Whole mode only in how the background is sampled, by little.
TEST(Renderer3D, EdgesModeStaysCloseToWholeFrameSupersampling) {
  const auto s = synthetic_walk(1.0, 30.0);
  Renderer3D whole(s, 320, 180, 2, Supersampling::Whole), edges(s, 320, 180, 2, Supersampling::Edges);
  std::vector<std::uint8_t> a(320 * 180 * 4), b(a.size());
  whole.render(12, a.data(), 320 * 4);
  edges.render(12, b.data(), 320 * 4);
  double sse = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (i % 4 != 3) sse += std::pow(double(a[i]) - double(b[i]), 2);
  const double psnr = 10 * std::log10(255.0 * 255.0 * 0.75 * double(a.size()) / sse);
  EXPECT_GT(psnr, 42.0) << psnr;  // measured 46.39 dB; at 1280x720 47.9
  EXPECT_CONTAINS(what_of([&] { Renderer3D(s, 160, 90, 2, Supersampling(7)); }), "supersampling mode 7");
}

TEST(WalkVideo, OneFramePerSampleWithProgress) {
  TempDir dir;
  VideoOptions opt;
  opt.out = dir.file("walk.mp4");
  opt.width = 160;
  opt.height = 90;
  opt.fps = 24;
  std::vector<int> done;
  opt.progress = [&](int d, int total) {
    EXPECT_EQ(total, 12);
    done.push_back(d);
  };
  render_walk_video(synthetic_walk(0.5, 24.0, 1.0), opt);
  EXPECT_EQ(done, (std::vector<int>{1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12}));
  const VideoInfo info = probe(opt.out);
  EXPECT_EQ(info.frames, 12);
  EXPECT_NEAR(info.duration_s, 0.5, 1.0 / 24);
}

TEST(WalkVideo, RejectsSamplesNotAtFrameTimesAndLeavesNoFile) {
  TempDir dir;
  VideoOptions opt;
  opt.out = dir.file("walk.mp4");
  opt.width = 160;
  opt.height = 90;
  opt.fps = 30;
  EXPECT_CONTAINS(what_of([&] { render_walk_video(synthetic_walk(0.5, 60.0), opt); }), "resample the motion at 30");
  EXPECT_CONTAINS(what_of([&] { render_walk_video({}, opt); }), "no samples");
  opt.width = 161;
  EXPECT_CONTAINS(what_of([&] { render_walk_video(synthetic_walk(0.5, 30.0), opt); }), "width 161");
  EXPECT_TRUE(dir.entries().empty());
}

}  // namespace
std::string bytes_of(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Encoding beside rendering changes nothing in the file; nor does running again with x264 on
// two threads (x264 is deterministic for a given thread count).
TEST(WalkVideo, OverlappedEncodingAndX264ThreadsGiveReproducibleBytes) {
  TempDir dir;
  const auto walk = synthetic_walk(1.0, 30.0);
  VideoOptions opt;
  opt.width = 320;
  opt.height = 180;
  opt.fps = 30;
  auto render = [&](const std::string& name, bool overlap, int threads) {
    opt.out = dir.file(name);
    opt.overlap = overlap;
    opt.encoder.threads = threads;
    render_walk_video(walk, opt);
    return bytes_of(opt.out);
  };
  const std::string seq = render("seq.mp4", false, 1);
  ASSERT_FALSE(seq.empty());
  EXPECT_EQ(render("overlap.mp4", true, 1), seq);
  const std::string t2 = render("t2a.mp4", true, 2);
  EXPECT_EQ(render("t2b.mp4", true, 2), t2);
  EXPECT_EQ(probe(dir.file("t2a.mp4")).frames, 30);
}

}  // namespace kneewalk::video
