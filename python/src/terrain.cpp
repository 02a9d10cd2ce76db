// The gait on rough ground (study/gsn.hpp, study/mfpt.hpp), set up as `kneewalk gsn` and `kneewalk mfpt` set
// it up: the gait sensitivity norm with its optional variance check, the mean first-passage time
// by Monte Carlo, and its Markov-chain estimate as the mfpt figure stage computes it.
#include <optional>
#include <nlohmann/json.hpp>

#include "bindings.hpp"
#include "model/fields.hpp"
#include "study/basin.hpp"
#include "study/gsn.hpp"
#include "study/mfpt.hpp"

namespace kneewalk::python {

namespace {

#define TERRAIN_MODEL_ARGS                                                                                             \
  py::arg("params") = py::none(), py::arg("reference") = py::none(), py::arg("scuffing") = "ends-step", py::kw_only(), \
  py::arg("slope") = 0.0
constexpr const char* kTerrainModelDoc =
    "params, reference: objects or dicts (default Table I and the Section 5.2 reference); scuffing:\n"
    "'ends-step' (the CLI's default) or 'ignored' (Sections 6.2-6.3, the figure stages' choice);\n"
    "slope [rad] as --slope.";

std::string number(const nlohmann::json& j, const char* key) {
  return j[key].is_number() ? format_number(j[key].get<double>()) : std::string("nan");
}

}  // namespace

void bind_terrain(py::module_& m) {
  m.def(
      "gsn",
      [](const std::optional<BipedParams>& p, const std::optional<ReferenceParams>& r, const std::string& scuffing,
         double slope, double check_sigma, int check_walks, int check_steps, std::uint64_t seed, int threads) {
        study::gsn::Config c;
        c.model = walker_inputs(p, r, scuffing, slope);
        c.check.sigma = checked("check_sigma", check_sigma, ValueDomain::between(0.0, 0.05));
        c.check.walks = static_cast<int>(checked_count("check_walks", check_walks, ValueDomain::count(2, 1e6)));
        c.check.steps = static_cast<int>(checked_count("check_steps", check_steps, ValueDomain::count(10, 1e7)));
        c.check.seed = seed;
        c.threads = static_cast<int>(threads_of(threads));
        nlohmann::json j;
        {
          py::gil_scoped_release unlocked;
          // The object `kneewalk gsn --json` prints.
          j = study::gsn::sidecar(study::gsn::run(c));
        }
        return StudyResult{"gsn",
                           "gsn_h=" + number(j, "gsn_h") + " per m, gsn_v=" + number(j, "gsn_v") + " per m/s" +
                               (j.contains("variance_check") ? ", with the variance check" : ""),
                           json_to_python(j)};
      },
      TERRAIN_MODEL_ARGS, py::arg("check_sigma") = 0.0, py::arg("check_walks") = 50, py::arg("check_steps") = 2000,
      py::arg("seed") = 1, py::arg("threads") = 0,
      (std::string("The gait sensitivity norm (H2) of the gait to ground height and to a hip kick, with\n"
                   "the gains of step period, step length and speed, as `kneewalk gsn`. check_sigma > 0 also\n"
                   "walks check_walks walks of check_steps steps on N(0, check_sigma^2) ground (walk i: terrain\n"
                   "walk i of `seed`) and compares the variances, as --check-sigma --check-walks --check-steps.\n\n") +
       kTerrainModelDoc +
       "\n\nReturns StudyResult; to_dict() is the `gsn --json` object (gsn_h, gsn_v, gain_h, gain_v,\n"
       "indicators, variance_check when asked). Raises RuntimeError when there is no stable gait.")
          .c_str());

  m.def(
      "mfpt",
      [](double sigma, const std::optional<BipedParams>& p, const std::optional<ReferenceParams>& r,
         const std::string& scuffing, double slope, int walks, int cap, std::uint64_t seed,
         const std::optional<std::string>& shard, int threads) {
        study::mfpt::Config c;
        c.model = walker_inputs(p, r, scuffing, slope);
        c.sigma = checked("sigma", sigma, {.lo = 0.0, .hi = 0.2, .lo_open = true});
        c.walks = static_cast<int>(checked_count("walks", walks, ValueDomain::count(1, 1e9)));
        c.cap = static_cast<int>(checked_count("cap", cap, ValueDomain::count(1, 1e9)));
        c.seed = seed;
        if (shard) c.shard = study::basin::parse_shard(*shard);
        c.threads = static_cast<int>(threads_of(threads));
        std::optional<study::mfpt::Result> run;
        nlohmann::json j;
        {
          py::gil_scoped_release unlocked;
          run = study::mfpt::run(c);
          // The keys and order of `kneewalk mfpt --json` (app/cli/mfpt_options.cpp).
          j = study::mfpt::estimate_json(run->estimate);
          j["sigma"] = c.sigma;
          j["cap"] = c.cap;
        }
        const auto& e = run->estimate;
        StudyResult out{"mfpt",
                        "sigma=" + format_number(c.sigma) + " m: MFPT " + format_number(e.mfpt) + " steps, 95 % [" +
                            format_number(e.lo) + ", " + format_number(e.hi) + "], " + std::to_string(e.falls) +
                            " falls of " + std::to_string(e.walks) + " walks",
                        json_to_python(j), json_to_python(study::mfpt::sidecar(*run))};
        out.tables["walks"] = dataset_to_dict(study::mfpt::to_dataset(*run));
        return out;
      },
      py::arg("sigma"), TERRAIN_MODEL_ARGS, py::arg("walks") = study::mfpt::Config{}.walks,
      py::arg("cap") = study::mfpt::Config{}.cap, py::arg("seed") = 1, py::arg("shard") = py::none(),
      py::arg("threads") = 0,
      (std::string("The mean first-passage time (steps to a fall) on i.i.d. normal terrain of standard\n"
                   "deviation sigma [m], by Monte Carlo: `walks` walks from the gait, each censored at `cap`\n"
                   "steps, walk i on the heights of terrain walk i of `seed`; shard 'I/N' walks only walks\n"
                   "i = I mod N. As `kneewalk mfpt --sigma S --walks N --cap C --seed K [--shard I/N]`.\n\n") +
       kTerrainModelDoc +
       "\n\nReturns StudyResult: to_dict() is the `mfpt --json` object (walks, falls, capped, steps, mfpt,\n"
       "lo, hi, sigma, cap); tables['walks'] the `-o` dataset (walk, steps, fell); meta its sidecar.")
          .c_str());

  m.def(
      "mfpt_markov",
      [](double sigma, const std::optional<BipedParams>& p, const std::optional<ReferenceParams>& r,
         const std::string& scuffing, double slope, int res, int dims, double span, int nodes, int threads) {
        study::mfpt::ConvergenceConfig c;
        c.model = walker_inputs(p, r, scuffing, slope);
        c.sigma = checked("sigma", sigma, {.lo = 0.0, .hi = 0.2, .lo_open = true});
        analysis::MarkovOptions o;
        o.res = static_cast<int>(checked_count("res", res, ValueDomain::count(2, 1000)));
        o.dims = static_cast<int>(checked_count("dims", dims, ValueDomain::count(1, 6)));
        o.span = checked("span", span, ValueDomain::positive());
        o.nodes = static_cast<int>(checked_count("nodes", nodes, ValueDomain::count(1, 64)));
        o.threads = static_cast<int>(threads_of(threads));
        nlohmann::json j;
        {
          py::gil_scoped_release unlocked;
          // The figure stage's own door (src/compute/terrain_data.cpp's markov_convergence rows).
          c.res = {o.res};
          c.markov = o;
          j = study::mfpt::sidecar(study::mfpt::run(c)).at("rows").at(0);
        }
        j["sigma"] = sigma;
        return StudyResult{"mfpt-markov",
                           "sigma=" + format_number(sigma) + " m: " + number(j, "from_gait") +
                               " steps from the gait, 1/(1 - lambda2) = " + number(j, "qsd") + ", " +
                               std::to_string(j["states"].get<std::size_t>()) + " states",
                           json_to_python(j)};
      },
      py::arg("sigma"), TERRAIN_MODEL_ARGS, py::arg("res") = analysis::MarkovOptions{}.res,
      py::arg("dims") = analysis::MarkovOptions{}.dims, py::arg("span") = analysis::MarkovOptions{}.span,
      py::arg("nodes") = analysis::MarkovOptions{}.nodes, py::arg("threads") = 0,
      (std::string("The mean first-passage time on N(0, sigma^2) terrain by the Markov chain of the mfpt\n"
                   "figure stage (analysis::markov_mfpt): a mesh of `res` points per axis along the `dims`\n"
                   "leading principal axes of the linearised stationary covariance (+-`span` standard\n"
                   "deviations), `nodes` Gauss-Legendre heights per node. No CLI command: the figure stage\n"
                   "`kneewalk figure-data mfpt` computes it per (R, sigma) with these options.\n\n") +
       kTerrainModelDoc +
       "\n\nReturns StudyResult; to_dict(): res, dims, states, from_gait (expected steps to a fall from the\n"
       "gait, the Monte Carlo mfpt's counterpart), qsd (1/(1 - lambda2), from the quasi-stationary\n"
       "distribution), lambda2, sigma.")
          .c_str());
}

}  // namespace kneewalk::python
