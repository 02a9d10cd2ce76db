// Fig. 9: knee-flexion references of eq. (4) beside the optimal pumping trajectory of Fig. 2.
#include <cmath>
#include <nlohmann/json.hpp>

#include "study/params_json.hpp"
#include "compute/figure_data.hpp"
#include "io/dataset.hpp"
#include "model/double_pendulum.hpp"

namespace kneewalk::figures {

namespace {

// Distance of a reference (eq. 4) from the optimal trajectory over [0, t_end], by the midpoint
// rule on n cells: L2 = sqrt(∫ (f − f_opt)² dt) and L1 = ∫ |f − f_opt| dt [rad·s^(1/2), rad·s].
struct Distance {
  double l2 = 0.0, l1 = 0.0;
};
Distance distance_to_optimal(const ReferenceParams& ref, double half, double t_end, int n) {
  Distance d;
  const double h = t_end / n;
  for (int i = 0; i < n; ++i) {
    const double t = (i + 0.5) * h;
    const double e = knee_reference(ref, t).f - (t >= half / 2 && t < half ? ref.Am : 0.0);
    d.l2 += e * e * h;
    d.l1 += std::abs(e) * h;
  }
  d.l2 = std::sqrt(d.l2);
  return d;
}
}  // namespace

void fig09_data(const Spec& spec, const std::string& dir, const DataOptions&) {
  const BipedParams p = spec.biped();
  const double Am = spec.number("reference.Am");
  const double t_end = spec.number("plot.t_end", 1.4);
  const int n = spec.integer("plot.samples", 1401);
  const double half = swing_half_period(p);
  const std::vector<double> deltas = spec.numbers("curves.delta"), tsets = spec.numbers("curves.Tset");
  if (deltas.size() != tsets.size())
    throw std::runtime_error(spec.path() + ": curves.delta and curves.Tset differ in length");

  std::vector<std::string> cols{"t", "optimal"};
  for (std::size_t k = 0; k < deltas.size(); ++k) cols.push_back("ref" + std::to_string(k));
  io::Dataset d(cols);
  for (int i = 0; i < n; ++i) {
    const double t = t_end * i / (n - 1);
    std::vector<std::string> row{io::number(t), io::number(t >= half / 2 && t < half ? Am : 0.0)};
    for (std::size_t k = 0; k < deltas.size(); ++k)
      row.push_back(io::number(knee_reference({Am, tsets[k], deltas[k]}, t).f));
    d.add_row(std::move(row));
  }
  // Section 6.2: "the reference trajectory is closest to the optimal trajectory when δ = 0.22 s"
  // (T_set = 0.8 s). The print defines no distance: both plain ones, δ on a 1 ms grid.
  const int cells = spec.integer("distance.cells", 14000);
  const double scan_tset = spec.number("distance.Tset", 0.8), scan_step = spec.number("distance.delta_step", 0.001);
  const double scan_to = spec.number("distance.delta_to", 0.4);
  double best_l2 = INFINITY, best_l1 = INFINITY, at_l2 = 0.0, at_l1 = 0.0;
  for (int k = 0; k * scan_step <= scan_to + 1e-12; ++k) {
    const double delta = std::round(k * scan_step * 1e9) / 1e9;
    const Distance dist = distance_to_optimal({Am, scan_tset, delta}, half, t_end, cells);
    if (dist.l2 < best_l2) best_l2 = dist.l2, at_l2 = delta;
    if (dist.l1 < best_l1) best_l1 = dist.l1, at_l1 = delta;
  }
  nlohmann::json curves_distance = nlohmann::json::array();
  std::vector<Distance> per_curve;
  for (std::size_t k = 0; k < deltas.size(); ++k) {
    per_curve.push_back(distance_to_optimal({Am, tsets[k], deltas[k]}, half, t_end, cells));
    curves_distance.push_back({{"reading", "curve " + std::to_string(k)},
                               {"delta", deltas[k]},
                               {"Tset", tsets[k]},
                               {"l2", per_curve.back().l2},
                               {"l1", per_curve.back().l1}});
  }
  nlohmann::json meta{
      {"figure", spec.id()},
      {"model", study::to_json(p)},
      {"Am", Am},
      {"curves", {{"delta", deltas}, {"Tset", tsets}}},
      {"optimal_switch_times", {half / 2, half}},
      {"distance", {{"Tset", scan_tset}, {"delta_step", scan_step}, {"cells", cells}}},
      {"closest_delta_l2", at_l2},
      {"closest_delta_l1", at_l1},
      {"closest_delta_by_reading", {at_l2, at_l1}},
      {"closest_delta",
       nlohmann::json::array({{{"reading", "L2: sqrt(∫(f − f_opt)² dt)"}, {"delta", at_l2}, {"distance", best_l2}},
                              {{"reading", "L1: ∫|f − f_opt| dt"}, {"delta", at_l1}, {"distance", best_l1}}})},
      {"curve_distances", curves_distance}};
  // Section 5.1, on the spec's curves in the printed order dashed (δ = 0, T_set = 0.8), solid
  // (0.2, 0.8), dotted (0, 1.2): among eq. (3)'s references the dotted one is closest, and the
  // delay brings the solid one closer than the dashed one (under both distances).
  if (per_curve.size() >= 3) {
    auto closer = [&](std::size_t a, std::size_t b) {
      return per_curve[a].l2 < per_curve[b].l2 && per_curve[a].l1 < per_curve[b].l1;
    };
    meta["dotted_closer_than_dashed"] = closer(2, 0);
    meta["solid_closer_than_dashed"] = closer(1, 0);
  }
  io::write_dataset(dataset_path(dir, spec.id()), d, meta);
}

}  // namespace kneewalk::figures
