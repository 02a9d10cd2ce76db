#include "study/speed_radius.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include "model/fields.hpp"
#include "study/field_error.hpp"
#include "study/params_json.hpp"

namespace kneewalk::study::speed_radius {

namespace {

std::vector<double> grid(const Config& c) {
  if (!(c.step > 0.0)) throw FieldError("step", "= " + format_number(c.step) + ": must be > 0");
  if (!(c.to >= c.from))
    throw FieldError("to", "= " + format_number(c.to) + " is below from = " + format_number(c.from));
  const double count = std::floor((c.to - c.from) / c.step + 1e-9) + 1.0;
  if (count > 1e4)
    throw FieldError("step", "= " + format_number(c.step) + ": the grid would hold " + format_number(count) +
                                 " radii, at most 10000");
  std::vector<double> out;
  for (int i = 0; i < static_cast<int>(count); ++i) out.push_back(c.from + i * c.step);
  return out;
}

Point gait_at(const Config& c, double R, const Vec3& guess) {
  Point p;
  p.R = R;
  sim::WalkerInputs in = c.model;
  in.params.R = R;
  const sim::Walker w(in.params, in.ref, in.sim());
  p.gait = analysis::locate_gait(w, guess, c.settle);
  if (p.gait.fp.converged) p.descriptors = analysis::describe(in.params, p.gait.step);
  return p;
}

}  // namespace

Result run(const Config& c, const Progress& progress) {
  Result r;
  r.config = c;
  const std::vector<double> radii = grid(c);
  r.points.resize(radii.size());
  const analysis::ProgressFn advance = progress.phase("speed_radius", radii.size());
  const auto at = [&](std::size_t i, const Vec3& guess) {
    r.points[i] = gait_at(c, radii[i], guess);
    if (advance) advance();
  };
  // Start at the radius nearest the model's own and continue outward both ways, each fixed
  // point the next one's guess, so that a branch is followed rather than jumped between.
  std::size_t start = 0;
  for (std::size_t i = 1; i < radii.size(); ++i)
    if (std::abs(radii[i] - c.model.params.R) < std::abs(radii[start] - c.model.params.R)) start = i;
  Vec3 guess = analysis::paper_fixed_point();
  for (std::size_t i = start; i < radii.size(); ++i) {
    at(i, guess);
    if (r.points[i].gait.fp.converged) guess = r.points[i].gait.fp.x;
  }
  guess = r.points[start].gait.fp.converged ? r.points[start].gait.fp.x : analysis::paper_fixed_point();
  for (std::size_t i = start; i-- > 0;) {
    at(i, guess);
    if (r.points[i].gait.fp.converged) guess = r.points[i].gait.fp.x;
  }
  return r;
}

io::Dataset to_dataset(const Result& r) {
  io::Dataset d({"R", "found", "speed", "step_period", "step_length", "specific_resistance", "max_multiplier"});
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const Point& p : r.points) {
    const bool found = p.gait.fp.converged;
    const analysis::GaitDescriptors& g = p.descriptors;
    d.add_row({io::number(p.R), found ? "1" : "0", io::number(found ? g.speed : nan),
               io::number(found ? g.step_period : nan), io::number(found ? g.step_length : nan),
               io::number(found ? g.specific_resistance : nan), io::number(found ? p.gait.fp.spectral_radius() : nan)});
  }
  return d;
}

nlohmann::json sidecar(const Result& r) {
  const Config& c = r.config;
  nlohmann::json walks = nullptr;
  for (const Point& p : r.points) {
    if (!p.gait.fp.converged) continue;
    if (walks.is_null()) walks = {{"from", p.R}, {"to", p.R}};
    walks["to"] = p.R;
  }
  return {{"study", "speed against the foot radius"},
          {"grid", {{"from", c.from}, {"to", c.to}, {"step", c.step}}},
          {"model", to_json(c.model.params)},
          {"reference", to_json(c.model.ref)},
          {"scuffing", sim::to_string(c.model.scuffing)},
          {"walks", walks}};
}

}  // namespace kneewalk::study::speed_radius
