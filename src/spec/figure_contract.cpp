#include "spec/figure_contract.hpp"

#include <algorithm>
#include <stdexcept>

namespace kneewalk::figures {

namespace {
// The telescopic gait's sidecar, shared by its time series and its poses
const std::vector<std::string> kTelescopicGaitKeys{"Tset",
                                                   "energy_rise_while_shortening",
                                                   "energy_start",
                                                   "far_final_distance",
                                                   "far_outcome",
                                                   "far_start",
                                                   "far_steps",
                                                   "figure",
                                                   "fixed_point",
                                                   "fixed_point_residual",
                                                   "impact_loss",
                                                   "lengthening_work",
                                                   "min_clearance_in_swing",
                                                   "multiplier_moduli",
                                                   "multipliers",
                                                   "period",
                                                   "period_minus_Tset",
                                                   "pumping_work",
                                                   "pumping_work_minus_impact_loss",
                                                   "rate",
                                                   "shortening_work",
                                                   "spectral_radius",
                                                   "speed",
                                                   "stable",
                                                   "start",
                                                   "steady_step_periods",
                                                   "step_length",
                                                   "telescopic"};
// The double pendulum's sidecar, the same for Figs. 6, 7 and 8
const std::vector<std::string> kDoublePendulumKeys{"Tset_sensitivity",
                                                   "actuated_within_first_half",
                                                   "energy_at_lock",
                                                   "energy_change_stretching",
                                                   "energy_end",
                                                   "energy_gain",
                                                   "energy_peak_flexion",
                                                   "energy_rise_bending",
                                                   "energy_start",
                                                   "figure",
                                                   "half_cycle_time",
                                                   "knee_lock_loss",
                                                   "model",
                                                   "pivot_to_com_change_bending",
                                                   "reference",
                                                   "theta0"};
// The A_m and δ sweeps' sidecars (Figs. 13 and 14)
const std::vector<std::string> kAmplitudeDelaySweepKeys{
    "continuation_start", "figure",           "first_scuffing", "from",  "max_steps", "model", "radii", "reference",
    "scuffing",           "settle_tolerance", "step",           "study", "summary",   "to",    "trends"};
// An orbit diagram's sidecar, shared by its orbit and its branches
const std::vector<std::string> kOrbitKeys{"from",   "model",     "per_radius", "period_tolerance", "radii",
                                          "record", "reference", "rows",       "scuffing",         "step",
                                          "study",  "to",        "transient"};
// The steady gait's sidecar (Fig. 10); its poses (Fig. 11) carry it without Section 5.1's walks.
const std::vector<std::string> kSteadyGaitKeys{"energy_change_while_stretching",
                                               "energy_rise_while_bending",
                                               "figure",
                                               "fixed_point",
                                               "fixed_point_period",
                                               "fixed_point_state",
                                               "impact_loss",
                                               "init",
                                               "knee_angle_max",
                                               "knee_gain_max",
                                               "knee_lock_loss",
                                               "midswing_clearance",
                                               "min_clearance_knee_bent",
                                               "model",
                                               "multiplier_moduli",
                                               "multipliers",
                                               "rate",
                                               "reference",
                                               "restoration_minus_impact_loss",
                                               "restored_per_step",
                                               "scuffed",
                                               "section51",
                                               "specific_resistance",
                                               "spectral_radius",
                                               "speed",
                                               "steady_minus_fixed_point_period",
                                               "steady_step_period",
                                               "steady_step_periods",
                                               "window"};

std::vector<std::string> without(std::vector<std::string> keys, const std::string& key) {
  std::erase(keys, key);
  return keys;
}
}  // namespace

// The keys are those the compute stages (src/compute) and the studies' sidecars (src/study)
// write; tests/draw/contract_test.cpp checks them against the sidecars written and the
// claims of paper/claims.toml and paper/extra/claims/ against them.
const std::vector<FigureContract>& figure_contracts() {
  static const std::vector<FigureContract> table{
      {"basin3d",
       "src/compute/basin3d_data.cpp",
       "render/draw/basin3d.cpp",
       {{"",
         "each initial state of the 3-D grid around the fixed point with its class, steps and period",
         {"fixed_point", "grids", "integrator", "metric", "model", "reference", "rules", "scuffing"}}}},
      {"dfc_basin",
       "src/compute/dfc_basin_data.cpp",
       "render/draw/dfc_basin.cpp",
       {{"",
         "each initial state of slice (b), uncontrolled and controlled, with its class, steps and period",
         {"comparison", "dfc", "figure", "fixed_point", "grids", "integrator", "metric", "model", "reference", "rows",
          "rules", "scuffing", "summary"}}}},
      {"dfc_compare",
       "src/compute/dfc_compare_data.cpp",
       "render/draw/dfc.cpp",
       {{"",
         "each step of the kicked walk, uncontrolled and controlled: θ̇1 after heel strike, the error, A_m",
         {"controlled_newton", "controlled_walk", "fixed_point", "gain", "gaits", "kick", "max_change", "model",
          "multipliers_controlled", "multipliers_uncontrolled", "period1", "period2", "reference", "rho_controlled",
          "rho_uncontrolled", "scuffing", "state", "steps", "uncontrolled_walk"}}}},
      {"dfc_region",
       "src/compute/dfc_region_data.cpp",
       "render/draw/dfc.cpp",
       {{"",
         "the spectral radius on the (A_m, K) grid, controlled and uncontrolled",
         {"Am_grid", "K_range", "K_samples", "gain", "model", "reference", "scuffing", "stabilisable", "stable_at_gain",
          "stable_uncontrolled", "state", "values"}}}},
      {"fig01",
       "src/compute/schematic_data.cpp",
       "render/draw/schematic.cpp",
       {{"", "the kneed biped's schematic marks (segments, masses, angles, labels)", {"figure", "model", "posture"}}}},
      {"fig02",
       "src/compute/fig02_data.cpp",
       "render/draw/fig02.cpp",
       {{"",
         "the optimal pumping cycle against time: angle, rate, length, position and energy",
         {"amplitude_error", "amplitude_gain", "arc_energy_drift", "energy_change_DE", "energy_gain", "energy_rise_BC",
          "figure", "flexion", "l_long", "l_short", "mass", "model", "points", "switching", "theta_A", "theta_D",
          "theta_D_closed_form"}}}},
      {"fig03",
       "src/compute/schematic_data.cpp",
       "render/draw/schematic.cpp",
       {{"",
         "the telescopic-leg biped's schematic marks",
         {"b2", "figure", "file", "model", "posture", "reference", "time"}}}},
      {"fig04",
       "src/compute/fig04_data.cpp",
       "render/draw/fig04.cpp",
       {{"", "the telescopic gait against time: angles, leg length, energy, force and clearance", kTelescopicGaitKeys},
        {"_sticks", "the telescopic walker's poses, one row per drawn instant", kTelescopicGaitKeys}}},
      {"fig05",
       "src/compute/schematic_data.cpp",
       "render/draw/schematic.cpp",
       {{"",
         "the double pendulum and its one-link model's schematic marks",
         {"figure", "flexion", "model", "pivot_to_com", "pivot_to_com_model", "theta2", "virtual_angle"}}}},
      {"fig06",
       "src/compute/fig06_data.cpp",
       "render/draw/fig06.cpp",
       {{"", "the double pendulum against time: angles, rates, energy, torque, pivot to centre of mass",
         kDoublePendulumKeys}}},
      {"fig07",
       "src/compute/fig06_data.cpp",
       "render/draw/fig06.cpp",
       {{"", "the double pendulum against time, the spec's window", kDoublePendulumKeys}}},
      {"fig08",
       "src/compute/fig06_data.cpp",
       "render/draw/fig06.cpp",
       {{"", "the double pendulum against time, the spec's window", kDoublePendulumKeys}}},
      {"fig09",
       "src/compute/fig09_data.cpp",
       "render/draw/fig09.cpp",
       {{"",
         "the knee-flexion references of eq. (4) and the optimal trajectory against time",
         {"Am", "closest_delta", "closest_delta_by_reading", "closest_delta_l1", "closest_delta_l2", "curve_distances",
          "curves", "distance", "dotted_closer_than_dashed", "figure", "model", "optimal_switch_times",
          "solid_closer_than_dashed"}}}},
      {"fig10",
       "src/compute/fig10_data.cpp",
       "render/draw/fig10.cpp",
       {{"", "the steady gait against time: phase, angles, rates, energy, torque, clearance, knee angle",
         kSteadyGaitKeys}}},
      {"fig11",
       "src/compute/fig10_data.cpp",
       "render/draw/fig10.cpp",
       {{"", "the walker's poses, one row per drawn instant", without(kSteadyGaitKeys, "section51")}}},
      {"fig12",
       "src/compute/fig12_data.cpp",
       "render/draw/sweep_render.cpp",
       {{"",
         "the gait along a2 for each foot radius: period, speed, specific resistance, clearance, multipliers",
         {"continuation_start", "figure", "first_scuffing", "from", "max_steps", "model", "radii", "readings",
          "reference", "scuffing", "settle_tolerance", "step", "study", "summary", "to", "trends"}}}},
      {"fig13",
       "src/compute/fig13_data.cpp",
       "render/draw/sweep_render.cpp",
       {{"", "the gait along A_m for each foot radius: period, speed, specific resistance, clearance, multipliers",
         kAmplitudeDelaySweepKeys}}},
      {"fig14",
       "src/compute/fig14_data.cpp",
       "render/draw/sweep_render.cpp",
       {{"", "the gait along δ for each foot radius: period, speed, specific resistance, clearance, multipliers",
         kAmplitudeDelaySweepKeys}}},
      {"fig15",
       "src/compute/fig15_data.cpp",
       "render/draw/fig15.cpp",
       {{"",
         "each initial state of the basin's slices with its class, steps and period",
         {"ball", "figure", "fixed_point", "grids", "integrator", "metric", "model", "reference", "rules", "scuffing",
          "summary"}}}},
      {"fig16",
       "src/compute/schematic_data.cpp",
       "render/draw/schematic.cpp",
       {{"",
         "the geometry at heel strike's schematic marks",
         {"extended_q", "figure", "hip_from_leg1", "hip_from_leg2", "model", "reference", "step_period"}}}},
      {"gsn",
       "src/compute/terrain_data.cpp",
       "render/draw/terrain.cpp",
       {{"",
         "the gait sensitivity norm to the ground height along the A_m and δ families, per foot radius",
         {"Am", "channels", "delta", "indicators", "model", "nominal", "radii", "reference", "scuffing", "study",
          "variance_check"}}}},
      {"mfpt",
       "src/compute/terrain_data.cpp",
       "render/draw/terrain.cpp",
       {{"",
         "the mean first passage time against σ per foot radius: Monte Carlo with its interval, Markov chains",
         {"cap", "markov", "markov_convergence", "model", "radii", "reference", "scuffing", "seed", "sigmas", "study",
          "summary", "tradeoff", "tradeoff_summary", "walks"}},
        {"_tradeoff",
         "the mean first passage time of the trade-off's gaits against σ",
         {"R", "cap", "gaits", "markov", "model", "optimiser", "radii", "reference", "scuffing", "seed", "sigmas",
          "study", "walks"}}}},
      {"optimize",
       "src/compute/optimize_data.cpp",
       "render/draw/optimize.cpp",
       {{"",
         "the knee-flexion profiles against time: Fig. 9's optimal, the nominal, eq. (4) and the spline",
         {"eq4", "figure", "improvement_percent", "limits_hold", "model", "spline", "spline_at_or_below_eq4", "table"}},
        {"_gait", "the optimised gait against time (Fig. 10's columns)", {"figure", "reference", "steps"}},
        {"_pareto",
         "the speed against specific resistance front: each minimum speed's optimum",
         {"family", "figure", "optimum_mu", "optimum_speed"}}}},
      {"orbit_am",
       "src/compute/orbit_data.cpp",
       "render/draw/orbit.cpp",
       {{"", "the continued walk's section state after each recorded heel strike, per foot radius and A_m", kOrbitKeys},
        {"_branches", "the Newton branches: each period's orbit points with their stability", kOrbitKeys}}},
      {"orbit_delta",
       "src/compute/orbit_data.cpp",
       "render/draw/orbit.cpp",
       {{"", "the continued walk's section state after each recorded heel strike, per foot radius and δ", kOrbitKeys},
        {"_branches", "the Newton branches: each period's orbit points with their stability", kOrbitKeys}}},
      {"speed_radius",
       "src/compute/speed_radius_data.cpp",
       "render/draw/speed_radius.cpp",
       {{"",
         "each foot radius: its gait found or not, speed, step period and length, μ, largest multiplier",
         {"grid", "model", "reference", "scuffing", "study", "walks"}}}},
  };
  return table;
}

const FigureContract* find_figure_contract(const std::string& id) {
  const auto& t = figure_contracts();
  const auto it = std::find_if(t.begin(), t.end(), [&](const FigureContract& c) { return c.id == id; });
  return it == t.end() ? nullptr : &*it;
}

const FigureContract& figure_contract(const std::string& id) {
  if (const FigureContract* c = find_figure_contract(id)) return *c;
  throw std::logic_error("figure '" + id + "' has no contract (src/spec/figure_contract.cpp)");
}

const DatasetContract& FigureContract::dataset(const std::string& part) const {
  const auto it =
      std::find_if(datasets.begin(), datasets.end(), [&](const DatasetContract& d) { return d.part == part; });
  if (it == datasets.end())
    throw std::logic_error("figure '" + id + "' declares no dataset " + dataset_name(part) +
                           " (src/spec/figure_contract.cpp)");
  return *it;
}

std::string FigureContract::dataset_name(const std::string& part) const { return id + part; }

std::string dataset_path(const std::string& dir, const std::string& id, const std::string& part) {
  const FigureContract& c = figure_contract(id);
  c.dataset(part);  // refuses an undeclared part
  return dir + "/" + c.dataset_name(part) + ".csv";
}

}  // namespace kneewalk::figures
