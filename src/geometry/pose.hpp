#pragma once
// Plain geometric snapshot of a walker, model-agnostic: what renderers draw. Header-only and
// below every layer, so renderers read poses without linking the model.
// Produced by a model's kinematics; renderers never see model equations.
#include <array>
#include <string>
#include <vector>

namespace kneewalk {

struct Vec2 {
  double x = 0.0;  // horizontal, +x is the walking direction
  double z = 0.0;  // vertical, ground at z = 0
};

struct LegPose {
  Vec2 hip;
  Vec2 knee;         // for a rigid or telescopic leg: a point on the leg
  Vec2 foot_centre;  // centre of the semicircular foot (the sole end when foot_radius == 0)
  double foot_radius = 0.0;
  double shank_angle = 0.0;  // from vertical, top toward +x; orients the semicircle (flat side up)
  bool support = false;
};

struct PointMass {
  Vec2 pos;
  double mass = 0.0;
};

struct WalkerPose {
  double t = 0.0;               // time since the start of the simulation [s]
  int step = 0;                 // index of the current step
  std::array<LegPose, 2> legs;  // [0] support leg, [1] swing leg
  std::vector<PointMass> masses;
};

// One frame's worth of data for animations: the pose plus the traces a live panel shows, in the
// units its TraceLabels name (which coordinate is actuated depends on the model).
struct AnimationSample {
  WalkerPose pose;
  double actuated = 0.0;  // what the actuator shapes: knee flexion [deg], swing-leg length [m]
  double energy = 0.0;    // total mechanical energy [J]
  double effort = 0.0;    // the actuator's torque [N m] or force [N]
};

// The panel's names and printf formats (with units) of AnimationSample::actuated and ::effort.
struct TraceLabels {
  std::string actuated = "swing knee flexion", actuated_format = "%.1f\u00b0";
  std::string effort = "knee torque", effort_format = "%.2f N m";
};

}  // namespace kneewalk
