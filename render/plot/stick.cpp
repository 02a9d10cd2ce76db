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

// The leg as drawn: hip, knee, foot centre, and with StickStyle::sole_only on to the middle of
// the sole, as Fig. 1 draws it (the shank's line runs through the centre to the sole).
std::vector<Vec2> leg_line(const LegPose& leg, const StickStyle& style) {
  std::vector<Vec2> pts{leg.hip, leg.knee, leg.foot_centre};
  if (style.sole_only && leg.foot_radius > 0)
    pts.push_back({leg.foot_centre.x - leg.foot_radius * std::sin(leg.shank_angle),
                   leg.foot_centre.z - leg.foot_radius * std::cos(leg.shank_angle)});
  return pts;
}

void stroke_path(cairo_t* cr, const Transform& t, const std::vector<Vec2>& pts, bool close) {
  cairo_new_path(cr);
  for (const Vec2& v : pts) cairo_line_to(cr, t.to_x(v.x), t.to_y(v.z));
  if (close) cairo_close_path(cr);
  cairo_stroke(cr);
}

}  // namespace

std::vector<Vec2> sole_outline(const LegPose& leg, double half_span, int segments) {
  // Straight down the leg is the shank angle plus a half turn.
  const double down = leg.shank_angle + std::numbers::pi;
  std::vector<Vec2> out;
  for (int i = 0; i <= segments; ++i) {
    const double a = down - half_span + 2 * half_span * i / segments;
    out.push_back(
        {leg.foot_centre.x + leg.foot_radius * std::sin(a), leg.foot_centre.z + leg.foot_radius * std::cos(a)});
  }
  return out;
}

Interval pose_extent(const WalkerPose& pose, const StickStyle& style) {
  Interval r{pose.legs[0].hip.x, pose.legs[0].hip.x};
  auto grow = [&](const Vec2& v) { r = {std::min(r.lo, v.x), std::max(r.hi, v.x)}; };
  for (const LegPose& leg : pose.legs) {
    for (const Vec2& v : {leg.hip, leg.knee, leg.foot_centre}) grow(v);
    if (leg.foot_radius <= 0) continue;
    for (const Vec2& v : style.sole_only ? sole_outline(leg, style.sole_half_span) : foot_outline(leg)) grow(v);
  }
  return r;
}

double spacing_apart(std::span<const WalkerPose> poses, double gap, const StickStyle& style) {
  double dx = 0.0;
  for (std::size_t i = 1; i < poses.size(); ++i)
    dx = std::max(dx, pose_extent(poses[i - 1], style).hi - pose_extent(poses[i], style).lo + gap);
  return dx;
}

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
      if (style.sole_only && leg.foot_radius > 0) {
        for (const Vec2& v : sole_outline(leg, style.sole_half_span)) grow(v.x, v.z);
        continue;
      }
      grow(leg.foot_centre.x - leg.foot_radius, leg.foot_centre.z - leg.foot_radius);
      grow(leg.foot_centre.x + leg.foot_radius, leg.foot_centre.z + leg.foot_radius);
    }
    for (const PointMass& m : placed.back().masses) grow(m.pos.x, m.pos.z);
  }
  if (style.equal_aspect) ax.set_equal_aspect(true, Anchor::Bottom);

  // What the drawing strokes, for labels that keep clear of it.
  auto lines = [placed, style](const Transform& t) {
    std::vector<Segment> out;
    auto add = [&](const std::vector<Vec2>& pts) {
      for (std::size_t i = 1; i < pts.size(); ++i)
        out.push_back({t(pts[i - 1].x, pts[i - 1].z), t(pts[i].x, pts[i].z)});
    };
    if (style.show_ground) out.push_back({{t.area().x, t.to_y(0.0)}, {t.area().right(), t.to_y(0.0)}});
    std::vector<Vec2> hips;
    for (const WalkerPose& pose : placed) {
      hips.push_back(pose.legs[0].hip);
      for (const LegPose& leg : pose.legs) {
        add(leg_line(leg, style));
        if (leg.foot_radius > 0) add(style.sole_only ? sole_outline(leg, style.sole_half_span) : foot_outline(leg));
      }
    }
    if (style.hip_path) add(hips);
    return out;
  };
  ax.custom(
      [placed = std::move(placed), style](cairo_t* cr, const Transform& t) {
        if (style.show_ground) {
          cairo_move_to(cr, t.area().x, t.to_y(0.0));
          cairo_line_to(cr, t.area().right(), t.to_y(0.0));
          detail::set_line(cr, LineStyle::Solid, style.ground_width);
          detail::set_color(cr, style.ground_color);
          cairo_stroke(cr);
        }
        if (style.hip_path && !placed.empty()) {
          std::vector<Vec2> hips;
          for (const WalkerPose& pose : placed) hips.push_back(pose.legs[0].hip);
          detail::set_line(cr, LineStyle::Solid, style.path_width);
          detail::set_color(cr, style.path_color);
          stroke_path(cr, t, hips, false);
        }
        detail::set_color(cr, style.color);
        for (const WalkerPose& pose : placed) {
          for (const LegPose& leg : pose.legs) {
            detail::set_line(cr, leg.support ? style.support_line : style.swing_line, style.line_width);
            stroke_path(cr, t, leg_line(leg, style), false);
            if (leg.foot_radius > 0 && style.sole_only) {
              // The sole alone, always solid: the leg's style tells support from swing.
              detail::set_line(cr, LineStyle::Solid, style.line_width);
              stroke_path(cr, t, sole_outline(leg, style.sole_half_span), false);
            } else if (leg.foot_radius > 0) {
              stroke_path(cr, t, foot_outline(leg), true);
            }
          }
          if (style.hip_path)
            detail::draw_marker(cr, Marker::Circle, t(pose.legs[0].hip.x, pose.legs[0].hip.z), style.mass_size,
                                style.color, true);
          if (!style.show_masses) continue;
          for (const PointMass& m : pose.masses)
            detail::draw_marker(cr, Marker::Circle, t(m.pos.x, m.pos.z), style.mass_size, style.color, true);
        }
      },
      first ? std::nullopt : std::optional<DataBox>(box), std::move(lines));
}

}  // namespace kneewalk::plot
