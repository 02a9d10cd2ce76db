// Fig. 15: basin of attraction — the three slices of Section 6.3 in one dataset.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iterator>
#include <utility>
#include <nlohmann/json.hpp>

#include "analysis/basin.hpp"
#include "study/basin.hpp"
#include "study/basin_ball.hpp"
#include "compute/figure_data.hpp"
#include "compute/basin_spec.hpp"

namespace kneewalk::figures {

namespace {

// "5.38 % in relative error" is not defined in the print: the ball's radius under each plain
// reading, from the same first exits along the directions (for any norm N the largest ball is
// min over rays of N(exit point − x*), since N scales along a ray).
struct Reading {
  const char* name;
  double (*norm)(const Vec3& y, const Vec3& dx, const Vec3& x);  // y: relative, dx: absolute deviation
};
const Reading readings[] = {
    {"component-wise relative, Euclidean norm (ours): sqrt(Σ(Δx_i/x*_i)²)",
     [](const Vec3& y, const Vec3&, const Vec3&) { return y.norm(); }},
    {"component-wise relative, max-norm: max|Δx_i/x*_i|",
     [](const Vec3& y, const Vec3&, const Vec3&) { return y.cwiseAbs().maxCoeff(); }},
    {"component-wise relative, 1-norm: Σ|Δx_i/x*_i|",
     [](const Vec3& y, const Vec3&, const Vec3&) { return y.cwiseAbs().sum(); }},
    {"‖Δx‖/‖x*‖ on the 3-D section (θ1, θ̇1, θ̇2)",
     [](const Vec3&, const Vec3& dx, const Vec3& x) { return dx.norm() / x.norm(); }},
    {"‖Δq‖/‖q*‖ in the 6-D state (θ1, θ2, θ3, θ̇1, θ̇2, θ̇3)",
     [](const Vec3&, const Vec3& dx, const Vec3& x) {
       // The 6-D state just after a heel strike: θ2 = θ3 = −θ1, θ̇3 = θ̇2.
       auto n6 = [](const Vec3& v) { return std::sqrt(3 * v[0] * v[0] + v[1] * v[1] + 2 * v[2] * v[2]); };
       return n6(dx) / n6(x);
     }},
};
constexpr std::size_t kReadings = std::size(readings);

// Reading I of the unit direction u: the ball search's gauge (BallOptions::gauges).
template <std::size_t I>
double gauge(const Vec3& u, const analysis::RelativeMetric& m) {
  return readings[I].norm(u, u.cwiseProduct(m.scale), m.center);
}
template <std::size_t... I>
std::vector<double (*)(const Vec3&, const analysis::RelativeMetric&)> gauges(std::index_sequence<I...>) {
  return {&gauge<I>...};
}

nlohmann::json ball_readings(const analysis::BallResult& ball, const analysis::RelativeMetric& m) {
  nlohmann::json rows = nlohmann::json::array();
  for (const Reading& r : readings) {
    double best = INFINITY;
    for (const auto& d : ball.directions) {
      const Vec3 y = d.exit * d.direction;
      best = std::min(best, r.norm(y, y.cwiseProduct(m.scale), m.center));
    }
    rows.push_back({{"reading", r.name}, {"radius_percent", 100.0 * best}});
  }
  return rows;
}

}  // namespace

void fig15_data(const Spec& spec, const std::string& dir, const DataOptions& opt) {
  study::basin::Config c;
  c.setup = basin_setup(spec);
  c.res = spec.integer("basin.res", study::basin::kDefaultSliceRes);
  c.threads = opt.threads;
  const study::basin::Result r = study::basin::run(c, opt.progress);
  const analysis::BasinModel& m = r.model;
  const std::vector<analysis::BasinGrid>& grids = r.grids;
  const io::Dataset d = study::basin::to_dataset(r);
  nlohmann::json meta = study::basin::sidecar(r);
  meta["figure"] = spec.id();
  for (const auto& g : grids) {
    const study::basin::Summary sum = study::basin::summarize(d, g.name);
    nlohmann::json shares = nlohmann::json::object();
    for (int k = 0; k < analysis::kBasinClassCount; ++k)
      if (sum.counts[k])
        shares[std::string(analysis::to_string(static_cast<analysis::BasinClass>(k)))] =
            sum.share(static_cast<analysis::BasinClass>(k));
    const double nearest = study::basin::slice_ball_radius(d, m.classifier.metric(), g.name);
    const double cell = study::basin::cell_diagonal(g, m.classifier.metric());
    meta["summary"][g.name] = {{"points", sum.points},         {"shares", shares},
                               {"mean_steps", sum.mean_steps}, {"nearest_non_member", nearest},
                               {"cell_diagonal", cell},        {"contains_fixed_point", nearest > cell}};
  }
  // The paper's 5.38 % ball, by bisection along evenly spread directions (spec: ball.directions).
  analysis::BallOptions bo;
  bo.directions = spec.integer("ball.directions", bo.directions);
  bo.minimum_only = true;  // only the minima under the readings below are kept
  bo.gauges = gauges(std::make_index_sequence<kReadings>{});
  const analysis::BallResult ball = study::basin_ball::run({c.setup, bo, std::nullopt, opt.threads}, opt.progress).ball;
  meta["ball"] = {{"radius_percent", 100.0 * ball.radius},
                  {"directions", bo.directions},
                  {"worst_direction", {ball.worst_direction[0], ball.worst_direction[1], ball.worst_direction[2]}},
                  {"worst_class", std::string(analysis::to_string(ball.worst_class))}};
  const nlohmann::json readings = ball_readings(ball, m.classifier.metric());
  meta["ball"]["readings"] = readings;
  std::vector<double> radii;
  for (const auto& r : readings) radii.push_back(r["radius_percent"].get<double>());
  meta["ball"]["radius_percent_by_reading"] = radii;
  io::write_dataset(dataset_path(dir, spec.id()), d, meta);
}

}  // namespace kneewalk::figures
