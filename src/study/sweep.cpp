#include "study/sweep.hpp"

#include <cmath>
#include <complex>
#include <nlohmann/json.hpp>

#include "study/params_json.hpp"

namespace kneewalk::study::sweep {

using namespace analysis;

namespace {

nlohmann::json summary_json(const Result& r) {
  nlohmann::json out = nlohmann::json::array();
  auto opt = [](const std::optional<double>& x) { return x ? nlohmann::json(*x) : nlohmann::json(nullptr); };
  for (const RadiusSummary& s : r.summary) {
    nlohmann::json j{{"R", s.R}, {"any_convergent", s.any}};
    if (s.any) {
      // range_end: the last convergent value when walking ended inside the grid; null when it
      // ran to the grid's end (then the grid, not the gait, ended the range).
      auto end = [](const RangeEnd& e) {
        const nlohmann::json found = e.found ? nlohmann::json(e.last) : nlohmann::json(nullptr);
        return nlohmann::json{{"last_convergent", e.last},
                              {"range_end", found},
                              {"first_failing", e.found ? nlohmann::json(e.first_bad) : nlohmann::json(nullptr)},
                              {"why", e.why}};
      };
      j["lower"] = end(s.lower);
      j["upper"] = end(s.upper);
      j["optimum"] = s.optimum;
      j["optimum_specific_resistance"] = s.optimum_mu;
      j["period_doublings"] = s.period_doublings;
      j["first_period2"] = opt(s.first_period2);
    }
    out.push_back(j);
  }
  return out;
}

}  // namespace

Result run(const Config& c, const Progress& progress) {
  const std::size_t work = c.radii.size() * sweep_grid(c.from, c.to, c.step).size();
  SweepResult s = run_sweep({.param = c.param,
                             .from = c.from,
                             .to = c.to,
                             .step = c.step,
                             .radii = c.radii,
                             .base = c.base,
                             .ref = c.ref,
                             .continuation = c.continuation,
                             .threads = c.threads},
                            progress.phase("sweep " + std::string(to_string(c.param)), work));
  return {c, std::move(s.grid), s.start_index, std::move(s.values), std::move(s.summary)};
}

nlohmann::json sidecar(const Result& r) {
  const Config& s = r.config;
  nlohmann::json j{{"study", std::string(to_string(s.param))},
                   {"from", s.from},
                   {"to", s.to},
                   {"step", s.step},
                   {"radii", s.radii},
                   {"model", to_json(s.base)},
                   {"reference", to_json(s.ref)},
                   {"scuffing", sim::to_string(s.continuation.scuffing)},
                   {"max_steps", s.continuation.max_steps},
                   {"settle_tolerance", s.continuation.settle_tolerance},
                   {"continuation_start", r.grid[r.start_index]},
                   {"summary", summary_json(r)}};
  // The multiplier columns are then the controlled map's three largest and its spectral radius.
  if (s.continuation.control) j["dfc"] = dfc::to_json(*s.continuation.control);
  return j;
}

io::Dataset to_dataset(const Result& r) {
  const std::string pname(to_string(r.config.param));
  io::Dataset d({"R",           pname,      "branch",    "period",        "T",
                 "V",           "mu",       "clearance", "min_clearance", "scuffed",
                 "orbit_T",     "orbit_V",  "orbit_mu",  "steps",         "outcome",
                 "fp_T",        "fp_V",     "fp_mu",     "fp_clearance",  "mult1_re",
                 "mult1_im",    "mult2_re", "mult2_im",  "mult3_re",      "mult3_im",
                 "mult_max_abs"});
  const std::string nan = "nan";
  for (std::size_t k = 0; k < r.values.size(); ++k) {
    for (std::size_t i = 0; i < r.grid.size(); ++i) {
      const SweepValue& v = r.values[k][i];
      std::vector<std::string> fp_cells;
      if (v.fp_converged) {
        fp_cells = {io::number(v.fp_gait.step_period), io::number(v.fp_gait.speed),
                    io::number(v.fp_gait.specific_resistance), io::number(v.fp_gait.clearance)};
        for (int j = 0; j < 3; ++j) {
          const auto z = j < static_cast<int>(v.multipliers.size()) ? v.multipliers[j] : std::complex<double>(NAN, NAN);
          fp_cells.push_back(io::number(z.real()));
          fp_cells.push_back(io::number(z.imag()));
        }
        fp_cells.push_back(io::number(v.multipliers.empty() ? NAN : std::abs(v.multipliers[0])));
      } else {
        fp_cells.assign(11, nan);
      }
      auto row_start = [&](int branch) {
        return std::vector<std::string>{io::number(r.config.radii[k]), io::number(r.grid[i]), std::to_string(branch),
                                        std::to_string(v.period())};
      };
      if (!v.branches.empty()) {
        for (int b = 0; b < v.period(); ++b) {
          const GaitDescriptors& g = v.branches[b].gait;
          std::vector<std::string> row = row_start(b);
          for (double x : {g.step_period, g.speed, g.specific_resistance, g.clearance, g.min_clearance})
            row.push_back(io::number(x));
          row.push_back(g.scuffed ? "1" : "0");
          for (double x : {v.mean_period, v.mean_speed, v.mean_specific_resistance}) row.push_back(io::number(x));
          row.push_back(std::to_string(v.steps));
          row.push_back(v.status());
          row.insert(row.end(), fp_cells.begin(), fp_cells.end());
          d.add_row(std::move(row));
        }
      } else {
        std::vector<std::string> row = row_start(0);
        for (int j = 0; j < 5; ++j) row.push_back(nan);
        row.push_back("0");
        for (int j = 0; j < 3; ++j) row.push_back(nan);
        row.push_back(std::to_string(v.steps));
        row.push_back(v.status());
        row.insert(row.end(), fp_cells.begin(), fp_cells.end());
        d.add_row(std::move(row));
      }
    }
  }
  return d;
}

}  // namespace kneewalk::study::sweep
