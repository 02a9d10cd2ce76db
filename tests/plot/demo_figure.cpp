#include "demo_figure.hpp"

#include <cmath>
#include <numbers>

#include "plot/stick.hpp"

namespace kneewalk::plot::demo {

std::vector<WalkerPose> step_poses(int n) {
  constexpr double thigh = 0.5, shank = 0.5, radius = 0.1;
  std::vector<WalkerPose> poses;
  for (int i = 0; i < n; ++i) {
    const double s = n > 1 ? static_cast<double>(i) / (n - 1) : 0.0;
    WalkerPose p;
    p.t = 0.6 * s;
    // Support leg: straight, rolling on its foot from leaning back to leaning forward.
    const double a = -0.3 + 0.6 * s;
    LegPose& st = p.legs[0];
    st.support = true;
    st.foot_radius = radius;
    st.shank_angle = a;
    st.foot_centre = {radius * a, radius};
    st.knee = {st.foot_centre.x + shank * std::sin(a), st.foot_centre.z + shank * std::cos(a)};
    st.hip = {st.knee.x + thigh * std::sin(a), st.knee.z + thigh * std::cos(a)};
    // Swing leg: the thigh swings forward and retracts a little before heel strike;
    // the knee flexes mid-swing and is straight again at both ends, so the foot clears the ground.
    const double b = 0.3 - 0.6 * s - 0.3 * std::sin(std::numbers::pi * s);
    const double c = b + 1.2 * std::sin(std::numbers::pi * s) * (1 - s);
    LegPose& sw = p.legs[1];
    sw.foot_radius = radius;
    sw.shank_angle = c;
    sw.hip = st.hip;
    sw.knee = {sw.hip.x - thigh * std::sin(b), sw.hip.z - thigh * std::cos(b)};
    sw.foot_centre = {sw.knee.x - shank * std::sin(c), sw.knee.z - shank * std::cos(c)};
    auto mid = [](Vec2 u, Vec2 v) { return Vec2{(u.x + v.x) / 2, (u.z + v.z) / 2}; };
    p.masses = {{st.hip, 10.0},
                {mid(st.hip, st.knee), 0.5},
                {mid(st.knee, st.foot_centre), 0.5},
                {mid(sw.hip, sw.knee), 0.5},
                {mid(sw.knee, sw.foot_centre), 0.5}};
    poses.push_back(p);
  }
  return poses;
}

Raster basin_map(int w, int h) {
  Raster r{w, h, 3, std::vector<std::uint8_t>(static_cast<std::size_t>(w) * h * 3), false};
  const std::uint8_t classes[3][3] = {{0xee, 0xee, 0xee}, {0x56, 0xb4, 0xe9}, {0x00, 0x72, 0xb2}};
  for (int j = 0; j < h; ++j) {
    for (int i = 0; i < w; ++i) {
      const double x = -0.4 + 0.8 * (i + 0.5) / w;  // theta_1(0)
      const double y = -2.0 + 4.0 * (j + 0.5) / h;  // theta_1 dot(0)
      // A tilted, swirling basin: walks (dark), walks after a while (light), falls (grey).
      const double u = (x - 0.05) / 0.25 + 0.3 * (y + 0.8);
      const double v = (y + 0.8) / 0.9 + 0.2 * std::sin(6 * x);
      const double q = u * u + v * v;
      const int k = q < 0.5 ? 2 : q < 1.6 ? 1 : 0;
      for (int ch = 0; ch < 3; ++ch) r.pixels[(static_cast<std::size_t>(j) * w + i) * 3 + ch] = classes[k][ch];
    }
  }
  return r;
}

Figure make_figure() {
  Figure fig(PhysicalSize::mm(174, 120), 2, 2);
  fig.set_metadata(meta::figure_id, "demo");
  fig.set_metadata(meta::parameters, "a=0.5 b=0.5 mu=0.2 gamma=0.01");

  std::vector<double> t, th1, th2, dth1, knee;
  for (int i = 0; i <= 200; ++i) {
    const double s = 2.0 * i / 200;
    t.push_back(s);
    th1.push_back(0.3 * std::cos(std::numbers::pi * s));
    th2.push_back(-0.25 * std::cos(std::numbers::pi * s + 0.4));
    dth1.push_back(-0.3 * std::numbers::pi * std::sin(std::numbers::pi * s) / 4);
    knee.push_back(0.35 * std::max(0.0, std::sin(2 * std::numbers::pi * s)));
  }
  Axes& a = fig.add_panel(0, 0);
  a.plot(t, th1, {.line = LineStyle::Solid, .label = "θ₁"});
  a.plot(t, th2, {.line = LineStyle::Dashed, .label = "θ₂"});
  a.plot(t, dth1, {.line = LineStyle::DashDot, .label = "θ̇₁ / 4"});
  a.plot(t, knee, {.width = 1.2, .line = LineStyle::Dotted, .label = "knee flexion"});
  a.set_xlabel("time <i>t</i> [s]").set_ylabel("angle [rad]").set_grid().legend(LegendLoc::UpperRight);
  a.set_ylim(-0.4, 0.85);

  Axes& b = fig.add_panel(0, 1);
  const std::vector<double> mu = {0.05, 0.1, 0.15, 0.2, 0.25, 0.3, 0.35, 0.4};
  std::vector<double> uk, uk2, uk3, lo, hi;
  for (double m : mu) {
    uk.push_back(1.8 * m - 0.2);
    uk2.push_back(0.9 - 2.2 * m);
    uk3.push_back(0.4 * std::sin(12 * m));
    lo.push_back(1.8 * m - 0.35);
    hi.push_back(1.8 * m - 0.05);
  }
  b.fill_between(mu, lo, hi, {.color = palette::blue, .opacity = 0.15, .label = "±1σ"});
  b.axhline(0.0, {.color = palette::grey, .width = 0.6, .line = LineStyle::Dashed});
  b.plot(mu, uk, {.color = palette::blue, .marker = Marker::Circle, .label = "stance"});
  b.scatter(mu, uk2,
            {.color = palette::vermillion, .marker = Marker::Square, .marker_filled = false, .label = "swing"});
  b.scatter(mu, uk3, {.color = palette::green, .marker = Marker::Diamond, .label = "heel strike"});
  b.annotate("optimum", {0.28, -0.45}, {0.2, uk3[3]}, {.size = 7, .anchor = Anchor::Left});
  b.set_xlabel("μ = <i>m</i><sub>t</sub> / <i>m</i><sub>h</sub>").set_ylabel("<i>u</i><sub>K</sub> [N m]");
  b.legend(LegendLoc::UpperRight);
  b.set_ylim(-0.7, 1.4);

  Axes& c = fig.add_panel(1, 0);
  c.image(basin_map(80, 60), {-0.4, 0.4}, {-2.0, 2.0});
  c.scatter(std::vector<double>{0.05}, std::vector<double>{-0.8},
            {.color = palette::vermillion, .marker = Marker::Triangle, .marker_size = 5, .label = "fixed point"});
  c.text(-0.35, 1.7, "falls", {.size = 7, .anchor = Anchor::Left});
  c.set_xlabel("θ₁(0) [rad]").set_ylabel("θ̇₁(0) [rad/s]").legend(LegendLoc::UpperRight);

  Axes& d = fig.add_panel(1, 1);
  draw_sticks(d, step_poses(5), {.dx = 0.45});
  d.set_xlabel("<i>x</i> [m]").set_ylim(-0.2, 1.1).show_yaxis(false).set_frame(Frame::Open);
  return fig;
}

}  // namespace kneewalk::plot::demo
