// Figs. 1, 3, 5 and 16: the models' schematics, drawn from their kinematics at the posture the
// spec names (schematic.*), so every length and angle shown is the model's own.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <nlohmann/json.hpp>

#include "study/params_json.hpp"
#include "analysis/gait.hpp"
#include "compute/figure_data.hpp"
#include "spec/schematic.hpp"
#include "compute/telescopic_config.hpp"
#include "model/double_pendulum.hpp"
#include "model/impact.hpp"

namespace kneewalk::figures {

namespace {

Vec2 along(Vec2 from, double angle, double distance) {
  const Vec2 d = direction(angle);
  return {from.x + distance * d.x, from.z + distance * d.z};
}
Vec2 minus(Vec2 a, Vec2 b) { return {a.x - b.x, a.z - b.z}; }

Vec3 posture(const Spec& spec) {
  const auto v = spec.numbers("schematic.posture");
  if (v.size() != 3) throw std::runtime_error(spec.path() + ": schematic.posture needs th1, th2, th3");
  return {v[0], v[1], v[2]};
}

void write(const Spec& spec, const std::string& dir, const Schematic& s, nlohmann::json meta) {
  meta["figure"] = spec.id();
  io::write_dataset(dataset_path(dir, spec.id()), s.dataset(), std::move(meta));
}

// The masses' labels in the order of KneedBiped::mass_points (m1, mH, m2, m3).
const char* const kMassLabels[4] = {"<i>m</i><sub>1</sub>, <i>I</i>", "<i>m</i><sub>H</sub>", "<i>m</i><sub>2</sub>",
                                    "<i>m</i><sub>3</sub>"};

}  // namespace

// Fig. 1: the robot in single support with the swing knee bent.
void fig01_data(const Spec& spec, const std::string& dir, const DataOptions&) {
  const KneedBiped model(spec.biped());
  const BipedParams& p = model.params();
  const Vec3 th = posture(spec);
  const Kinematics k = kinematics(model, th, 0.0);
  const Vec2 stance_sole = along(k.stance_foot, th[0], -p.R), swing_sole = along(k.swing_foot, th[2], -p.R);

  Schematic s;
  s.panel(0, "");
  const double x_lo = std::min(k.stance_foot.x, k.swing_foot.x) - 1.3 * p.R;
  const double x_hi = std::max(k.stance_foot.x, k.swing_foot.x) + 1.3 * p.R;
  s.add(Mark::Ground, {x_lo, 0.0}, {x_hi, 0.0});
  s.foot(k.stance_foot, p.R, th[0]).foot(k.swing_foot, p.R, th[2]);
  s.add(Mark::Link, stance_sole, k.hip).add(Mark::Link, k.hip, k.knee).add(Mark::Link, k.knee, swing_sole);
  s.add(Mark::Joint, k.stance_knee).add(Mark::Joint, k.knee).add(Mark::Joint, k.hip);
  s.add(Mark::Centre, k.stance_foot).add(Mark::Centre, k.swing_foot);
  const Vec2 at[4] = {k.stance_com, k.hip, k.thigh_mass, k.shank_mass};
  const char* place[4] = {"w", "n", "e", "s"};
  const auto& points = model.mass_points();
  for (int i = 0; i < 4; ++i) s.add(Mark::Mass, at[i], {}, points[i].m, kMassLabels[i], place[i]);

  // Angles from the vertical, where each segment's lower part leaves room for them.
  s.angle_from_vertical(k.stance_foot, th[0], 0.2, "θ<sub>1</sub>");
  s.angle_from_vertical(k.knee, th[1], 0.13, "θ<sub>2</sub>");
  s.angle_from_vertical(swing_sole, th[2], 0.16, "θ<sub>3</sub>");

  // Lengths as the model defines them: r1 from the sole, r2 from the hip, r3 from the knee.
  const double gap = 0.07;
  s.dimension(stance_sole, k.stance_foot, -gap, "<i>R</i>");
  s.dimension(stance_sole, k.stance_com, -2 * gap, "<i>r</i><sub>1</sub>");
  s.dimension(stance_sole, k.hip, -3 * gap, "<i>l</i>");
  s.dimension(k.thigh_mass, k.hip, gap, "<i>r</i><sub>2</sub>");
  s.dimension(k.knee, k.hip, 2 * gap, "<i>a</i><sub>2</sub>");
  s.dimension(k.shank_mass, k.knee, gap, "<i>r</i><sub>3</sub>");
  s.dimension(swing_sole, k.knee, -2 * gap, "<i>a</i><sub>3</sub>");

  // Axes of the walking plane.
  const Vec2 origin{x_lo + 0.1, 0.12};
  s.add(Mark::Arrow, origin, {origin.x + 0.2, origin.z}, 0.0, "<i>x</i>");
  s.add(Mark::Arrow, origin, {origin.x, origin.z + 0.2}, 0.0, "<i>z</i>");

  write(spec, dir, s, {{"model", study::to_json(p)}, {"posture", {th[0], th[1], th[2]}}});
}

// Fig. 3: the telescopic-leg biped of Fig. 4's parameters, its swing-leg mass pumped toward the
// hip by eq. (2) at the spec's time into the step.
void fig03_data(const Spec& spec, const std::string& dir, const DataOptions&) {
  const study::telescopic::Setup setup = telescopic_setup(spec);
  const TelescopicParams& p = setup.params;
  const auto v = spec.numbers("schematic.posture");
  if (v.size() != 2) throw std::runtime_error(spec.path() + ": schematic.posture needs th1, th2");
  const double t = spec.number("schematic.time");
  const double b2 = leg_reference(p, setup.ref, t).b;
  const TelescopicKinematics k = telescopic_kinematics(p, {v[0], v[1]}, b2);

  Schematic s;
  s.panel(0, "");
  const double x_lo = std::min(k.stance_foot.x, k.swing_foot.x) - 0.25,
               x_hi = std::max(k.stance_foot.x, k.swing_foot.x) + 0.25;
  s.add(Mark::Ground, {x_lo, 0.0}, {x_hi, 0.0});
  s.add(Mark::Link, k.stance_foot, k.hip).add(Mark::Link, k.hip, k.swing_foot);
  // The telescopic part: the mass slides along the swing leg, carrying the leg below it.
  s.add(Mark::Slider, along(k.hip, v[1], -0.35 * b2), along(k.hip, v[1], -0.85 * b2));
  s.add(Mark::Joint, k.hip);
  s.add(Mark::Mass, k.hip, {}, p.mH, "<i>m</i><sub>H</sub>", "n");
  s.add(Mark::Mass, k.stance_mass, {}, p.m, "<i>m</i>", "e");
  s.add(Mark::Mass, k.swing_mass, {}, p.m, "<i>m</i>", "w");
  s.angle_from_vertical(k.stance_foot, v[0], 0.2, "θ<sub>1</sub>");
  s.angle_from_vertical(k.swing_foot, v[1], 0.2, "θ<sub>2</sub>");
  s.dimension(k.stance_foot, k.hip, -0.14, "<i>l</i>");
  s.dimension(k.stance_mass, k.hip, -0.07, "<i>b</i><sub>1</sub>");
  s.dimension(k.swing_mass, k.hip, 0.07, "<i>b</i><sub>2</sub>");

  nlohmann::json meta = to_json(setup);
  meta.update({{"posture", v}, {"time", t}, {"b2", b2}});
  write(spec, dir, s, std::move(meta));
}

// Fig. 5: (a) Section 4's double pendulum, the swing leg hanging from a fixed pivot, with its
// virtual telescopic pendulum from the pivot to the centre of mass; (b) the equivalent one-link
// pendulum with a prismatic joint carrying the whole mass at that distance.
void fig05_data(const Spec& spec, const std::string& dir, const DataOptions&) {
  const KneedBiped model(spec.biped());
  const BipedParams& p = model.params();
  const double th2 = spec.number("schematic.theta2"), flexion = spec.number("schematic.flexion");
  const Vec3 th = full_angles(0.0, th2, flexion);
  // The stance leg stands upright; its hip is the pendulum's pivot, moved to the origin.
  const Kinematics k = kinematics(model, th, 0.0);
  auto at = [&](Vec2 v) { return minus(v, k.hip); };
  const Vec2 pivot{0.0, 0.0}, knee = at(k.knee), end = along(at(k.swing_foot), th[2], -p.R);
  const Vec2 m2 = at(k.thigh_mass), m3 = at(k.shank_mass);
  const double m = p.m2 + p.m3;
  const Vec2 com{(p.m2 * m2.x + p.m3 * m3.x) / m, (p.m2 * m2.z + p.m3 * m3.z) / m};
  const double length = std::hypot(com.x, com.z);
  const double phi = std::atan2(-com.x, -com.z);  // from the downward vertical, as θ2

  Schematic s;
  const double half_width = 0.25;
  s.panel(0, "Double pendulum");
  s.add(Mark::Ceiling, {-half_width, 0.0}, {half_width, 0.0});
  s.add(Mark::Link, pivot, knee).add(Mark::Link, knee, end);
  s.add(Mark::Joint, pivot).add(Mark::Joint, knee);
  s.add(Mark::Mass, m2, {}, p.m2, "<i>m</i><sub>2</sub>", "e")
      .add(Mark::Mass, m3, {}, p.m3, "<i>m</i><sub>3</sub>", "w");
  s.add(Mark::Virtual, pivot, com).add(Mark::Centre, com, {}, 0.0, "G", "w");
  s.angle_from_vertical(pivot, th[1], 0.2, "θ<sub>2</sub>", false);
  s.angle_from_vertical(knee, th[2], 0.14, "θ<sub>3</sub>", false);
  s.add(Mark::Label, knee, {}, 0.0, "<i>u</i><sub>K</sub>", "w");
  s.dimension(pivot, knee, 0.07, "<i>a</i><sub>2</sub>");
  s.dimension(knee, end, 0.07, "<i>a</i><sub>3</sub>");

  s.panel(1, "Equivalent one-link model");
  s.add(Mark::Ceiling, {-half_width, 0.0}, {half_width, 0.0});
  s.add(Mark::Link, pivot, com).add(Mark::Joint, pivot);
  s.add(Mark::Slider, along(pivot, phi + std::numbers::pi, 0.45 * length),
        along(pivot, phi + std::numbers::pi, 0.75 * length));
  s.add(Mark::Mass, com, {}, m, "<i>m</i><sub>2</sub> + <i>m</i><sub>3</sub>", "e");
  s.angle_from_vertical(pivot, phi, 0.2, "φ", false);
  s.dimension(pivot, com, 0.06, "<i>r</i>(<i>t</i>)");

  write(spec, dir, s,
        {{"model", study::to_json(p)},
         {"theta2", th2},
         {"flexion", flexion},
         {"pivot_to_com", length},
         {"virtual_angle", phi},
         {"pivot_to_com_model", pendulum_pivot_to_com(model, th2, {flexion, 0.0, 0.0})}});
}

// Fig. 16: the geometry at heel strike in Appendix B's extended coordinates, at the strike that
// ends a step of the steady gait (one step from the printed fixed point).
void fig16_data(const Spec& spec, const std::string& dir, const DataOptions&) {
  const sim::Walker walker(spec.biped(), spec.reference());
  const KneedBiped& model = walker.model();
  const BipedParams& p = model.params();
  const sim::StepResult step = walker.step(sim::from_section(analysis::paper_fixed_point()));
  if (step.outcome != sim::Outcome::Walked)
    throw std::runtime_error(spec.path() + ": the step from the fixed point did not end in a heel strike");
  const ExtendedState e = extend(model, step.before_impact.th, step.before_impact.dth, 0.0);
  struct Leg {
    Vec2 centre, knee, hip;
    double shank, thigh;
  };
  Leg legs[2];
  for (int i = 0; i < 2; ++i) {
    const Vec2 centre{e.q[4 * i], e.q[4 * i + 1]};
    const double shank = e.q[4 * i + 2], thigh = e.q[4 * i + 3];
    const Vec2 knee = along(centre, shank, p.a3 - p.R);
    legs[i] = {centre, knee, along(knee, thigh, p.a2), shank, thigh};
  }

  Schematic s;
  s.panel(0, "");
  const double x_lo = std::min(legs[0].centre.x, legs[1].centre.x) - 1.3 * p.R;
  const double x_hi = std::max(legs[0].centre.x, legs[1].centre.x) + 1.3 * p.R;
  s.add(Mark::Ground, {x_lo, 0.0}, {x_hi, 0.0});
  const char* centre_label[2] = {"(<i>x</i><sub>1</sub>, <i>z</i><sub>1</sub>)",
                                 "(<i>x</i><sub>2</sub>, <i>z</i><sub>2</sub>)"};
  for (int i = 0; i < 2; ++i) {
    const Leg& l = legs[i];
    const std::string n = std::to_string(i + 1);
    s.foot(l.centre, p.R, l.shank);
    s.add(Mark::Link, along(l.centre, l.shank, -p.R), l.knee).add(Mark::Link, l.knee, l.hip);
    s.add(Mark::Joint, l.knee);
    s.add(Mark::Centre, l.centre, {}, 0.0, centre_label[i], i == 0 ? "sw" : "se");
    // The shank's angle at its sole end, the thigh's at the knee: the foot centre lies only
    // a3 − R below the knee.
    s.angle_from_vertical(along(l.centre, l.shank, -p.R), l.shank, 0.16, "θ<sub>" + n + "1</sub>");
    s.angle_from_vertical(l.knee, l.thigh, 0.14, "θ<sub>" + n + "2</sub>");
  }
  s.add(Mark::Joint, legs[0].hip);
  // Lengths of eq. (23) along the striking leg, and the foot radius down to the contact point.
  const Leg& b = legs[1];
  s.dimension(b.centre, b.knee, -0.07, "<i>a</i><sub>3</sub> − <i>R</i>");
  s.dimension(b.knee, b.hip, -0.07, "<i>a</i><sub>2</sub>");
  s.dimension(b.centre, {b.centre.x, 0.0}, -0.05, "<i>R</i>");
  s.add(Mark::Label, along(legs[0].centre, legs[0].shank, -0.2), {}, 0.0, "leg 1", "w");
  s.add(Mark::Label, along(b.centre, b.shank, -0.2), {}, 0.0, "leg 2", "e");

  write(spec, dir, s,
        {{"model", study::to_json(p)},
         {"reference", study::to_json(walker.reference())},
         {"extended_q", {e.q[0], e.q[1], e.q[2], e.q[3], e.q[4], e.q[5], e.q[6], e.q[7]}},
         {"hip_from_leg1", {legs[0].hip.x, legs[0].hip.z}},
         {"hip_from_leg2", {legs[1].hip.x, legs[1].hip.z}},
         {"step_period", step.duration}});
}

}  // namespace kneewalk::figures
