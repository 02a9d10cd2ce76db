#include "plot/stick.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "plot/cairo_util.hpp"

namespace kneewalk::plot {
namespace {

WalkerPose shifted(WalkerPose p, double dx) {
  for (LegPose& leg : p.legs) {
    leg.hip.x += dx;
    leg.knee.x += dx;
    leg.foot_centre.x += dx;
  }
  for (PointMass& m : p.masses) m.pos.x += dx;
  return p;
}

void stroke_path(cairo_t* cr, const Transform& t, const std::vector<Vec2>& pts, bool close) {
  cairo_new_path(cr);
  for (const Vec2& v : pts) cairo_line_to(cr, t.to_x(v.x), t.to_y(v.z));
  if (close) cairo_close_path(cr);
  cairo_stroke(cr);
}

}  // namespace

std::vector<Vec2> foot_outline(const LegPose& leg, int segments) {
  const double a = leg.shank_angle;
  const double r = leg.foot_radius;
  // u points up the shank, towards the knee; p lies along the flat diameter.
  const Vec2 u{std::sin(a), std::cos(a)};
  const Vec2 p{std::cos(a), -std::sin(a)};
  std::vector<Vec2> out;
  for (int i = 0; i <= segments; ++i) {
    const double phi = std::numbers::pi * i / segments;
    out.push_back({leg.foot_centre.x + r * (std::cos(phi) * p.x - std::sin(phi) * u.x),
                   leg.foot_centre.z + r * (std::cos(phi) * p.z - std::sin(phi) * u.z)});
  }
  return out;
}

void draw_sticks(Axes& ax, std::span<const WalkerPose> poses, const StickStyle& style) {
  std::vector<WalkerPose> placed;
  DataBox box{{0.0, 0.0}, {0.0, 0.0}};  // the ground at z = 0 is always in view
  bool first = true;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    placed.push_back(shifted(poses[i], style.dx * static_cast<double>(i)));
    auto grow = [&](double x, double z) {
      if (first) box.x = {x, x};
      first = false;
      box.x = {std::min(box.x.lo, x), std::max(box.x.hi, x)};
      box.y = {std::min(box.y.lo, z), std::max(box.y.hi, z)};
    };
    for (const LegPose& leg : placed.back().legs) {
      grow(leg.hip.x, leg.hip.z);
      grow(leg.knee.x, leg.knee.z);
      grow(leg.foot_centre.x - leg.foot_radius, leg.foot_centre.z - leg.foot_radius);
      grow(leg.foot_centre.x + leg.foot_radius, leg.foot_centre.z + leg.foot_radius);
    }
    for (const PointMass& m : placed.back().masses) grow(m.pos.x, m.pos.z);
  }
  if (style.equal_aspect) ax.set_equal_aspect(true, Anchor::Bottom);

  ax.custom(
      [placed = std::move(placed), style](cairo_t* cr, const Transform& t) {
        if (style.show_ground) {
          cairo_move_to(cr, t.area().x, t.to_y(0.0));
          cairo_line_to(cr, t.area().right(), t.to_y(0.0));
          detail::set_line(cr, LineStyle::Solid, style.ground_width);
          detail::set_color(cr, style.ground_color);
          cairo_stroke(cr);
        }
        detail::set_color(cr, style.color);
        for (const WalkerPose& pose : placed) {
          for (const LegPose& leg : pose.legs) {
            detail::set_line(cr, leg.support ? style.support_line : style.swing_line, style.line_width);
            stroke_path(cr, t, {leg.hip, leg.knee, leg.foot_centre}, false);
            if (leg.foot_radius > 0) stroke_path(cr, t, foot_outline(leg), true);
          }
          if (!style.show_masses) continue;
          for (const PointMass& m : pose.masses)
            detail::draw_marker(cr, Marker::Circle, t(m.pos.x, m.pos.z), style.mass_size, style.color, true);
        }
      },
      first ? std::nullopt : std::optional<DataBox>(box));
}

}  // namespace kneewalk::plot
