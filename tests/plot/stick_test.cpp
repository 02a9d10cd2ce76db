// Stick diagrams: foot geometry and where the ink lands.
#include <gtest/gtest.h>

#include <cmath>

#include "demo_figure.hpp"
#include "plot/stick.hpp"
#include "test_util.hpp"

namespace kneewalk::plot {
namespace {

using testing::Pixels;
using testing::to_pixels;

TEST(Stick, FootIsASemicircleAwayFromTheKnee) {
  for (double a : {0.0, 0.3, -0.5}) {
    LegPose leg;
    leg.foot_centre = {1.0, 0.1};
    leg.foot_radius = 0.1;
    leg.shank_angle = a;
    const std::vector<Vec2> pts = foot_outline(leg, 16);
    ASSERT_EQ(pts.size(), 17u);
    const Vec2 up{std::sin(a), std::cos(a)};  // towards the knee
    for (const Vec2& p : pts) {
      const double dx = p.x - 1.0, dz = p.z - 0.1;
      EXPECT_NEAR(std::hypot(dx, dz), 0.1, 1e-12);
      EXPECT_LE(dx * up.x + dz * up.z, 1e-12);  // never on the knee's side
    }
    // The ends span the flat diameter, across the shank.
    const double ex = pts.back().x - pts.front().x, ez = pts.back().z - pts.front().z;
    EXPECT_NEAR(std::hypot(ex, ez), 0.2, 1e-12);
    EXPECT_NEAR(ex * up.x + ez * up.z, 0.0, 1e-12);
    // Midway round the arc: straight down the shank from the centre.
    EXPECT_NEAR(pts[8].x, 1.0 - 0.1 * up.x, 1e-12);
    EXPECT_NEAR(pts[8].z, 0.1 - 0.1 * up.z, 1e-12);
  }
}

// A walker standing with legs apart: support leg (dashed) to the right.
WalkerPose stance() {
  WalkerPose p;
  p.legs[0] = {{0, 1}, {0.25, 0.55}, {0.45, 0.1}, 0.1, 0.4, true};
  p.legs[1] = {{0, 1}, {-0.25, 0.55}, {-0.45, 0.1}, 0.1, -0.4, false};
  p.masses = {{{0, 1}, 10}};
  return p;
}

struct Rendered {
  Figure fig{PhysicalSize::mm(80, 60)};
  Transform t;
  std::string png;
};

Rendered render_sticks(std::vector<WalkerPose> poses, const StickStyle& style) {
  Rendered r;
  r.fig.set_dpi(200).set_panel_labels(PanelLabels::None);
  Axes& ax = r.fig.add_panel(0, 0);
  draw_sticks(ax, poses, style);
  ax.set_frame(Frame::None).show_xaxis(false).show_yaxis(false);
  r.t = r.fig.layout()[0].transform;
  r.png = r.fig.render(Format::Png);
  return r;
}

TEST(Stick, InkLandsOnLegsFeetAndGround) {
  const Rendered r = render_sticks({stance()}, {.line_width = 1.5});
  const Pixels p(r.png);
  auto ink = [&](double x, double z) {
    const Point q = to_pixels(r.fig, r.t(x, z));
    return p.darkness_near(q.x, q.y, 2);
  };
  EXPECT_GT(ink(-0.35, 0.325), 400);                                            // swing shank, solid
  EXPECT_GT(ink(0, 1), 600);                                                    // hip mass
  EXPECT_GT(ink(-0.45 + 0.1 * std::sin(0.4), 0.1 - 0.1 * std::cos(0.4)), 300);  // bottom of the swing foot
  EXPECT_GT(ink(r.t.xlim().lo + 0.02, 0.0), 400);                               // the ground, far from the walker
  EXPECT_LT(ink(0, 0.5), 30);                                                   // between the legs
  EXPECT_LT(ink(-0.4, 0.9), 30);                                                // beside the hip
  // Equal scales: the round feet stay round.
  EXPECT_NEAR(r.t.scale_x(), r.t.scale_y(), 1e-9 * r.t.scale_x());
}

// Fraction of inked samples along a segment in data coordinates.
double inked_share(const Rendered& r, Vec2 a, Vec2 b) {
  const Pixels p(r.png);
  int inked = 0;
  const int n = 200;
  for (int i = 0; i < n; ++i) {
    const double s = 0.1 + 0.8 * i / (n - 1);
    const Point q = to_pixels(r.fig, r.t(a.x + s * (b.x - a.x), a.z + s * (b.z - a.z)));
    inked += p.darkness_near(q.x, q.y, 1) > 250;
  }
  return static_cast<double>(inked) / n;
}

TEST(Stick, SupportLegsDashedSwingLegsSolid) {
  const Rendered r = render_sticks({stance()}, {.line_width = 1.5, .show_masses = false});
  EXPECT_GT(inked_share(r, {0, 1}, {-0.25, 0.55}), 0.97);  // swing thigh
  const double support = inked_share(r, {0, 1}, {0.25, 0.55});
  EXPECT_LT(support, 0.9);
  EXPECT_GT(support, 0.4);
}

TEST(Stick, SuccessivePosesShiftedByDx) {
  const Rendered r = render_sticks({stance(), stance()}, {.dx = 1.5});
  EXPECT_GE(r.t.xlim().hi, 1.5 + 0.55);  // autoscaled to include the shifted pose's foot
  const Pixels p(r.png);
  const Point second_hip = to_pixels(r.fig, r.t(1.5, 1.0));
  const Point gap = to_pixels(r.fig, r.t(0.75, 1.0));
  EXPECT_GT(p.darkness_near(second_hip.x, second_hip.y, 2), 600);
  EXPECT_LT(p.darkness_near(gap.x, gap.y, 2), 30);
}

TEST(Stick, DemoStepStaysOnTheGround) {
  for (const WalkerPose& pose : demo::step_poses(7)) {
    EXPECT_NEAR(pose.legs[0].foot_centre.z, pose.legs[0].foot_radius, 1e-12);  // support foot rolls on z = 0
    EXPECT_GE(pose.legs[1].foot_centre.z - pose.legs[1].foot_radius, -1e-9);   // swing foot never below it
  }
}

}  // namespace
}  // namespace kneewalk::plot
