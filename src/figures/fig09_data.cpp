// Fig. 9: knee-flexion references of eq. (4) beside the optimal pumping trajectory of Fig. 2.
#include <cmath>

#include "figures/figure_data.hpp"
#include "io/dataset.hpp"
#include "model/kneed_biped.hpp"

namespace kneewalk::figures {

namespace {
// Half-period of small swings of the straight swing leg about a fixed hip: the optimal
// (Lavrovskii–Formalskii) pumping shortens the pendulum at the bottom of the swing (t = T/4 of
// the full period) and lengthens it at the extreme (T/2), both instantaneously.
double swing_half_period(const BipedParams& p) {
  const double I_hip = p.m2 * p.r2 * p.r2 + p.m3 * (p.a2 + p.r3) * (p.a2 + p.r3);
  const double md = p.m2 * p.r2 + p.m3 * (p.a2 + p.r3);
  return M_PI * std::sqrt(I_hip / (md * p.g));
}
}  // namespace

void fig09_data(const Spec& spec, const std::string& dir, const DataOptions&) {
  const BipedParams p = spec.biped();
  const double Am = spec.number("reference.Am");
  const double t_end = spec.number("plot.t_end", 1.4);
  const int n = spec.integer("plot.samples", 1401);
  const double half = swing_half_period(p);
  const std::vector<double> deltas = spec.numbers("curves.delta"), tsets = spec.numbers("curves.Tset");
  if (deltas.size() != tsets.size()) throw std::runtime_error(spec.path() + ": curves.delta and curves.Tset differ in length");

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
  nlohmann::json meta{{"figure", spec.id()},
                      {"model", io::to_json(p)},
                      {"Am", Am},
                      {"curves", {{"delta", deltas}, {"Tset", tsets}}},
                      {"optimal_switch_times", {half / 2, half}}};
  io::write_dataset(dir + "/" + spec.id() + ".csv", d, meta);
}

}  // namespace kneewalk::figures
