#pragma once
// Stick diagrams of walker postures (as in the paper's Fig. 11) inside an Axes.
#include <span>

#include "geometry/pose.hpp"
#include "plot/axes.hpp"
#include "plot/style.hpp"

namespace kneewalk::plot {

struct StickStyle {
  Color color = palette::black;
  double line_width = 1.0;  // legs and feet [pt]
  LineStyle support_line = LineStyle::Dashed;
  LineStyle swing_line = LineStyle::Solid;
  bool show_masses = true;
  double mass_size = 3.0;  // dot diameter [pt]
  bool show_ground = true;
  Color ground_color = palette::black;
  double ground_width = 0.8;  // [pt]
  double dx = 0.0;            // pose i is shifted by i * dx in x [m]
  // Equal scales on both axes (growing the limits upwards, so the ground stays
  // at the bottom): feet are round and lengths compare.
  bool equal_aspect = true;
  // Feet as their soles only, the arc `sole_half_span` [rad] either side of the shank's line
  // (as the schematics draw them), instead of the whole half disc.
  bool sole_only = false;
  double sole_half_span = 0.7;
  // The hips of successive poses joined by a thin line, with a dot at each hip.
  bool hip_path = false;
  Color path_color = palette::grey;
  double path_width = 0.5;  // [pt]
};

// Adds one artist drawing every pose in order: each leg as the polyline
// hip -> knee -> foot centre; its semicircular foot to scale (radius
// foot_radius about foot_centre, the flat diameter across the shank
// direction (sin a, cos a), a = shank_angle, the arc away from the knee);
// point masses as dots; the ground z = 0 across the whole panel. The poses'
// extent (feet included) takes part in autoscaling.
void draw_sticks(Axes& ax, std::span<const WalkerPose> poses, const StickStyle& style = {});

// Outline of a semicircular foot as `segments` + 1 points from one end of the
// diameter round the arc to the other, in data coordinates.
std::vector<Vec2> foot_outline(const LegPose& leg, int segments = 32);
// The sole of a foot: its arc `half_span` [rad] either side of the line from the knee's side
// through the centre, as `segments` + 1 points.
std::vector<Vec2> sole_outline(const LegPose& leg, double half_span, int segments = 16);
// Horizontal extent [m] of what draw_sticks draws of one pose (legs and feet).
Interval pose_extent(const WalkerPose& pose, const StickStyle& style = {});
// The smallest StickStyle::dx with which no pose's extent reaches into the next one's, less
// `gap` [m]: successive poses side by side, none overprinting another.
double spacing_apart(std::span<const WalkerPose> poses, double gap, const StickStyle& style = {});

}  // namespace kneewalk::plot
