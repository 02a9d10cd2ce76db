#include "study/basin_ball.hpp"

#include <chrono>
#include <cmath>
#include <nlohmann/json.hpp>

#include "analysis/parallel.hpp"
#include "study/basin.hpp"

namespace kneewalk::study::basin_ball {

namespace {
constexpr double kPaperRadius = 0.0538;  // Section 6.3: 5.38 %
}  // namespace

Result run(const Config& c, const Progress& progress) {
  analysis::check_ball_options(c.ball);  // before the fixed point: a bad march fails at once
  const auto t0 = std::chrono::steady_clock::now();
  Result r{c, analysis::make_basin_model(c.setup), {}, {}, 0.0};
  r.ball = analysis::basin_ball(r.model.classifier, c.ball, analysis::thread_count(c.threads),
                                progress.phase("basin-ball", static_cast<std::size_t>(c.ball.directions)));
  if (c.slices)
    for (const char* g : {"a", "b", "c"}) {
      const double sr = basin::slice_ball_radius(*c.slices, r.model.classifier.metric(), g);
      if (std::isfinite(sr)) r.slice_radii.emplace_back(g, sr);
    }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

io::Dataset to_dataset(const Result& r) {
  io::Dataset d({"direction", "u_theta1", "u_dtheta1", "u_dtheta2", "exit", "exit_class"});
  for (std::size_t k = 0; k < r.ball.directions.size(); ++k) {
    const auto& b = r.ball.directions[k];
    d.add_row({std::to_string(k), io::number(b.direction[0]), io::number(b.direction[1]), io::number(b.direction[2]),
               io::number(b.exit), std::string(analysis::to_string(b.exit_class))});
  }
  return d;
}

nlohmann::json sidecar(const Result& r) {
  const analysis::BallOptions& o = r.config.ball;
  nlohmann::json j = basin::model_json(r.config.setup, r.model);
  j["ball"] = {{"directions", o.directions},
               {"march", o.march},
               {"max_radius", o.max_radius},
               {"tolerance", o.tolerance},
               {"radius", r.ball.radius}};
  return j;
}

nlohmann::json summary(const Result& r) {
  const analysis::BallResult& b = r.ball;
  const Vec3 worst = r.model.classifier.metric().along(b.worst_direction, b.radius);
  nlohmann::json slices = nlohmann::json::object();
  for (const auto& [g, radius] : r.slice_radii) slices[g] = radius;
  return {{"radius", b.radius},
          {"paper", kPaperRadius},
          {"directions", r.config.ball.directions},
          {"worst_direction", {b.worst_direction[0], b.worst_direction[1], b.worst_direction[2]}},
          {"worst_point", {worst[0], worst[1], worst[2]}},
          {"exit_class", analysis::to_string(b.worst_class)},
          {"slice_radii", slices},
          {"seconds", r.seconds}};
}

}  // namespace kneewalk::study::basin_ball
