#include "study/trajectory.hpp"

#include <nlohmann/json.hpp>

#include "analysis/gait.hpp"
#include "analysis/terrain.hpp"
#include "io/dataset.hpp"
#include "model/kneed_biped.hpp"
#include "study/params_json.hpp"

namespace kneewalk::study::trajectory {

double worst_rows(const Config& c) { return c.steps * c.model.sim().max_step_time * c.rate; }

void run(const Config& c, const RowFn& row) {
  const sim::Walker w(c.model.params, c.model.ref, c.model.sim());
  const KneedBiped& model = w.model();
  std::vector<double> heights, level;  // level[k]: step k's stance level
  if (c.terrain_sigma > 0.0) {
    heights = analysis::terrain_heights(c.seed, 0, c.steps, c.terrain_sigma);
    level.assign(heights.size(), 0.0);
    for (std::size_t k = 1; k < heights.size(); ++k) level[k] = level[k - 1] + heights[k - 1];
  }
  sim::Sampler sampler;
  sampler.dt = 1.0 / c.rate;
  sampler.emit = [&](const sim::Sample& s) {
    Kinematics k = kinematics(model, s.state.th, s.x_foot);
    if (!level.empty()) k.hip.z += level[static_cast<std::size_t>(s.step)];
    const double values[] = {s.t,
                             double(s.step),
                             double(s.phase),
                             s.state.th[0],
                             s.state.th[1],
                             s.state.th[2],
                             s.state.dth[0],
                             s.state.dth[1],
                             s.state.dth[2],
                             s.energy,
                             s.torque,
                             s.clearance,
                             s.state.th[2] - s.state.th[1],
                             k.hip.x,
                             k.hip.z,
                             hip_to_swing_com(model, s.state.th)};
    row(values);
  };
  const sim::JointState start = sim::from_section(c.init.value_or(analysis::paper_fixed_point()));
  sim::WalkResult walk;
  if (c.control) {
    analysis::dfc::ControlledStepper stepper(w, *c.control);
    walk =
        sim::walk_steps_with(start, c.steps, &sampler, [&](int i, const sim::JointState& s, double x_foot, double t) {
          return stepper.step(s, x_foot, t, &sampler,
                              heights.empty() ? sim::Ground{} : sim::terrain_ground(heights, i));
        });
  } else {
    walk = heights.empty() ? sim::walk(w, start, c.steps, &sampler) : sim::walk_terrain(w, start, heights, &sampler);
  }
  if (walk.outcome != sim::Outcome::Walked)
    throw WalkEnded("the walk ended at step " + std::to_string(walk.steps.size()) + ": " +
                        std::string(sim::to_string(walk.outcome)),
                    walk.outcome);
}

void write(const Config& c, const std::string& csv_path) {
  io::DatasetWriter out(csv_path, kColumns);
  run(c, [&](std::span<const double> values) { out.add_row(values); });
  out.commit(sidecar(c));
}

nlohmann::json sidecar(const Config& c) {
  const Vec3 x = c.init.value_or(analysis::paper_fixed_point());
  nlohmann::json j{{"study", "trajectory"},
                   {"model", to_json(c.model.params)},
                   {"reference", to_json(c.model.ref)},
                   {"scuffing", sim::to_string(c.model.scuffing)},
                   {"steps", c.steps},
                   {"rate", c.rate},
                   {"start", {x[0], x[1], x[2]}}};
  if (c.terrain_sigma > 0.0) j["terrain"] = {{"sigma", c.terrain_sigma}, {"seed", c.seed}};
  if (c.control) j["dfc"] = analysis::dfc::to_json(*c.control);
  return j;
}

}  // namespace kneewalk::study::trajectory
