// Fig. 15: basin of attraction — the three slices of Section 6.3 in one dataset.
#include <filesystem>

#include "analysis/basin.hpp"
#include "analysis/parallel.hpp"
#include "figures/figure_data.hpp"
#include "figures/basin_spec.hpp"
#include "io/progress.hpp"

namespace kneewalk::figures {

void fig15_data(const Spec& spec, const std::string& dir, const DataOptions& opt) {
  const analysis::BasinSetup s = basin_setup(spec);
  const int res = spec.integer("basin.res", 101);
  const analysis::BasinModel m = analysis::make_basin_model(s);
  std::vector<analysis::BasinGrid> grids;
  for (char c : {'a', 'b', 'c'}) grids.push_back(analysis::paper_slice(c, m.gait.fp.x, res));

  // All three slices in one parallel loop, so the threads stay busy to the end.
  std::vector<std::pair<std::size_t, std::size_t>> work;
  for (std::size_t g = 0; g < grids.size(); ++g)
    for (std::size_t i = 0; i < grids[g].size(); ++i) work.emplace_back(g, i);
  std::vector<analysis::BasinPoint> pts(work.size());
  io::Progress progress("fig15 basin", work.size());
  analysis::parallel_for(work.size(), analysis::thread_count(opt.threads), [&](std::size_t k) {
    pts[k] = m.classifier.classify(grids[work[k].first].point(work[k].second));
    progress.advance();
  });

  io::Dataset d(analysis::basin_columns());
  std::size_t pos = 0;
  for (const auto& g : grids) {
    const auto idx = analysis::shard_indices(g.size(), {});
    analysis::append_rows(d, g, idx, {pts.begin() + pos, pts.begin() + pos + g.size()});
    pos += g.size();
  }
  nlohmann::json meta = analysis::basin_meta(s, m, grids);
  meta["figure"] = spec.id();
  for (const auto& g : grids) {
    const analysis::BasinSummary sum = analysis::summarize(d, g.name);
    nlohmann::json shares = nlohmann::json::object();
    for (int k = 0; k < analysis::kBasinClassCount; ++k)
      if (sum.counts[k]) shares[std::string(analysis::to_string(static_cast<analysis::BasinClass>(k)))] = sum.share(static_cast<analysis::BasinClass>(k));
    meta["summary"][g.name] = {{"points", sum.points},
                               {"shares", shares},
                               {"mean_steps", sum.mean_steps},
                               {"nearest_non_member", analysis::slice_ball_radius(d, m.classifier.metric(), g.name)}};
  }
  // The paper's 5.38 % ball, by bisection along evenly spread directions (spec: ball.directions).
  analysis::BallOptions bo;
  bo.directions = spec.integer("ball.directions", bo.directions);
  const analysis::BallResult ball = analysis::basin_ball(m.classifier, bo, analysis::thread_count(opt.threads));
  meta["ball"] = {{"radius_percent", 100.0 * ball.radius},
                  {"directions", bo.directions},
                  {"worst_direction", {ball.worst_direction[0], ball.worst_direction[1], ball.worst_direction[2]}},
                  {"worst_class", std::string(analysis::to_string(ball.worst_class))}};
  io::write_dataset(dir + "/" + spec.id() + ".csv", d, meta);
}

}  // namespace kneewalk::figures
