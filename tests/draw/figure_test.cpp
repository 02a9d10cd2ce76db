// Each figure of Sections 4–5 is computed from its spec, rendered small, and compared with a
// golden PNG; the numbers the figures claim are checked on the same datasets.
// KNEEWALK_UPDATE_GOLDEN=1 rewrites the goldens instead (make golden), never automatically.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <set>
#include <nlohmann/json.hpp>

#include "figure_test_data.hpp"
#include "report/claims.hpp"
#include "draw/figure_render.hpp"
#include "plot/image_compare.hpp"

using namespace kneewalk;
using namespace kneewalk::figures::testing;
namespace fs = std::filesystem;

namespace {

class FigureImage : public ::testing::TestWithParam<std::string> {};

}  // namespace

TEST_P(FigureImage, MatchesGolden) {
  const std::string id = GetParam();
  const figures::Spec spec = paper_spec(id).with_dpi(40);  // small goldens
  data_of(id);
  const fs::path out = work_dir() / id;
  pipeline::figure_stages(id).render(spec, work_dir().string(), out.string());
  for (const char* ext : {".png", ".pdf", ".svg"}) EXPECT_TRUE(fs::exists(out.string() + ext)) << ext;

  const fs::path golden = fs::path(kSource) / "tests/golden/figures" / (id + ".png");
  if (const char* up = std::getenv("KNEEWALK_UPDATE_GOLDEN"); up && std::string(up) == "1") {
    fs::copy_file(out.string() + ".png", golden, fs::copy_options::overwrite_existing);
    GTEST_SKIP() << "golden rewritten: " << golden;
  }
  ASSERT_TRUE(fs::exists(golden)) << "no golden " << golden << " (make golden)";
  const std::string diff = out.string() + "_diff.png";
  const plot::ImageDiff d = plot::compare_png(out.string() + ".png", golden.string(), 16, diff);
  ASSERT_TRUE(d.same_size) << id;
  // Tolerance: anti-aliasing differences of a different Cairo/pixman build move few pixels;
  // a changed curve, label or layout moves far more than 0.5 % of them.
  EXPECT_LT(d.differing_fraction, 0.005) << id << " differs; diff image: " << diff;
  EXPECT_LT(d.mean_abs_diff, 2.0) << id << "; diff image: " << diff;
}

INSTANTIATE_TEST_SUITE_P(Paper, FigureImage,
                         ::testing::Values("fig01", "fig02", "fig03", "fig04", "fig05", "fig06", "fig07", "fig08",
                                           "fig09", "fig10", "fig11", "fig16"),
                         [](const auto& info) { return info.param; });  // filter by id: *MatchesGolden/fig04

TEST(FigureClaims, PendulumGainsEnergyOverTheActuatedCycle) {
  const nlohmann::json m = sidecar("fig06");
  EXPECT_GT(m["energy_end"].get<double>(), m["energy_start"].get<double>());
}

TEST(FigureClaims, PendulumEnergyRisesWhileBendingAndFallsWhileStretching) {
  const nlohmann::json m = sidecar("fig07");
  const double start = m["energy_start"], peak = m["energy_peak_flexion"], lock = m["energy_at_lock"];
  EXPECT_GT(peak, start + 1.0);
  EXPECT_LT(lock, peak - 1.0);
}

TEST(FigureClaims, KneeLockLosesLessThanOnePercentOfTheGain) {
  const nlohmann::json m = sidecar("fig07");
  EXPECT_LT(m["knee_lock_loss"].get<double>(), 0.01 * m["energy_gain"].get<double>());
}

TEST(FigureClaims, PendulumShortensWhileTheKneeBends) {
  const io::Dataset d = dataset("fig08");
  const auto r = d.numbers("pivot_to_com"), t = d.numbers("t");
  double shortest = r.front(), t_short = 0;
  for (std::size_t i = 0; i < r.size(); ++i)
    if (r[i] < shortest) shortest = r[i], t_short = t[i];
  EXPECT_LT(shortest, r.front() - 0.05);
  EXPECT_NEAR(t_short, 0.5, 0.05);  // at peak flexion, T_set / 2
}

TEST(FigureClaims, SteadyStepPeriodEqualsTheFixedPoints) {
  const nlohmann::json m = sidecar("fig10");
  EXPECT_NEAR(m["steady_step_period"].get<double>(), m["fixed_point_period"].get<double>(), 1e-6);
  EXPECT_NEAR(m["steady_step_period"].get<double>(), 0.872, 1e-3);
  EXPECT_GE(m["steady_step_periods"].size(), 3u);
}

TEST(FigureClaims, FootClearsTheGroundInMidSwing) {
  const io::Dataset d = dataset("fig10");
  const auto c = d.numbers("clearance"), k = d.numbers("knee_angle");
  // While the knee is bent the swing foot is above the ground.
  for (std::size_t i = 0; i < c.size(); ++i)
    if (k[i] > 0.05) {
      EXPECT_GT(c[i], 0.0) << "sample " << i;
    }
}

TEST(FigureClaims, KneeAnglePeaksAtTheAmplitude) {
  const io::Dataset d = dataset("fig10");
  const auto k = d.numbers("knee_angle");
  EXPECT_NEAR(*std::max_element(k.begin(), k.end()), 1.2, 2e-3);
  EXPECT_GE(*std::min_element(k.begin(), k.end()), -1e-12);
}

TEST(FigureClaims, EnergyRisesWhileTheKneeBendsInTheGait) {
  const io::Dataset d = dataset("fig10");
  const auto e = d.numbers("energy"), k = d.numbers("knee_angle"), t = d.numbers("t");
  // Across one bending: energy at peak flexion exceeds the energy at its start.
  std::size_t start = 1;
  while (start < k.size() && !(k[start - 1] == 0.0 && k[start] > 0.0)) ++start;
  ASSERT_LT(start, k.size());
  std::size_t peak = start;
  while (peak + 1 < k.size() && k[peak + 1] >= k[peak]) ++peak;
  EXPECT_GT(e[peak], e[start] + 1.0);
  (void)t;
}

TEST(FigureClaims, PumpedAmplitudeFollowsTheClosedForm) {
  const nlohmann::json m = sidecar("fig02");
  const double L = m["l_long"], S = m["l_short"], thA = m["theta_A"], thD = m["theta_D"];
  // Table I: hip to the straight swing leg's centre of mass, (1 kg · 0.2 m + 4 kg · 0.7 m) / 5 kg.
  EXPECT_NEAR(L, 0.6, 1e-12);
  EXPECT_LT(S, L);
  // Energy on the arcs and angular momentum at the shortening give the amplitude at D.
  EXPECT_NEAR(1.0 - std::cos(thD), std::pow(L / S, 3) * (1.0 - std::cos(thA)), 1e-8);
  EXPECT_GT(thD, std::abs(thA));
  // θ̇ jumps by (L/S)² at B -> C.
  EXPECT_NEAR(m["points"]["C"]["dtheta"].get<double>(), (L / S) * (L / S) * m["points"]["B"]["dtheta"].get<double>(),
              1e-12);
}

// pumping_gain with no offset is the optimal cycle itself, and moving either switch loses energy.
TEST(FigureClaims, SwitchingAtBAndDGainsTheMost) {
  const nlohmann::json m = sidecar("fig02");
  const nlohmann::json& s = m["switching"];
  EXPECT_NEAR(s["optimal_gain"].get<double>(), m["energy_gain"].get<double>(), 1e-9);
  ASSERT_EQ(s["shifted"].size(), 25u);
  for (const auto& x : s["shifted"]) {
    if (x["shorten_offset"].get<double>() == 0.0 && x["lengthen_offset"].get<double>() == 0.0) continue;
    EXPECT_LT(x["energy_gain"].get<double>(), s["optimal_gain"].get<double>()) << x.dump();
  }
}

TEST(FigureClaims, PumpingEnergyRisesAtTheBottomAndFallsLessAtRest) {
  const nlohmann::json p = sidecar("fig02")["points"];
  auto e = [&](const char* q) { return p[q]["energy"].get<double>(); };
  EXPECT_GT(e("C"), e("B"));
  EXPECT_LT(e("E"), e("D"));
  EXPECT_LT(e("D") - e("E"), e("C") - e("B"));
  EXPECT_GT(e("E"), e("A"));
  // The arcs conserve energy: each row before E (the last, after the lengthening) has its arc's.
  const io::Dataset d = dataset("fig02");
  const auto energy = d.numbers("energy"), length = d.numbers("length");
  for (std::size_t i = 0; i + 1 < energy.size(); ++i)
    EXPECT_NEAR(energy[i], length[i] == length.front() ? e("A") : e("C"), 1e-8) << "row " << i;
}

TEST(FigureClaims, TelescopicGaitIsStableAndMeetsTheSettlingTime) {
  const nlohmann::json m = sidecar("fig04");
  EXPECT_TRUE(m["stable"].get<bool>());
  EXPECT_LT(m["spectral_radius"].get<double>(), 1.0);
  for (double mu : m["multiplier_moduli"]) EXPECT_LT(mu, 1.0);
  ASSERT_EQ(m["multipliers"].size(), m["multiplier_moduli"].size());
  for (std::size_t i = 0; i < m["multipliers"].size(); ++i)
    EXPECT_DOUBLE_EQ(std::hypot(m["multipliers"][i][0].get<double>(), m["multipliers"][i][1].get<double>()),
                     m["multiplier_moduli"][i].get<double>());
  EXPECT_GE(m["period"].get<double>(), m["telescopic"]["reference"]["Tset"].get<double>());
  EXPECT_GT(m["step_length"].get<double>(), 0.0);
  // The recorded steps are the steady gait: each lasts the fixed point's period.
  for (double T : m["steady_step_periods"]) EXPECT_NEAR(T, m["period"].get<double>(), 1e-6);
  // Sustained: a walk from a far start settles onto the gait.
  EXPECT_EQ(m["far_outcome"], "walked");
  EXPECT_LT(m["far_final_distance"].get<double>(), 1e-3);
  // The point foot never dips below the ground between the strikes (scuffing does not end steps here).
  for (double c : dataset("fig04").numbers("clearance")) EXPECT_GE(c, -1e-12);
}

TEST(FigureClaims, TelescopicPumpingRestoresTheHeelStrikeLoss) {
  const nlohmann::json m = sidecar("fig04");
  const double work = m["pumping_work"], loss = m["impact_loss"];
  EXPECT_GT(loss, 0.0);
  EXPECT_NEAR(work, loss, 1e-6);
  // The same balance on the recorded energy: the rise over each step and the drop at its strike.
  const io::Dataset d = dataset("fig04");
  const auto e = d.numbers("energy"), step = d.numbers("step");
  std::size_t first = 0;
  int strikes = 0;
  for (std::size_t i = 1; i <= e.size(); ++i) {
    if (i < e.size() && step[i] == step[first]) continue;
    EXPECT_NEAR(e[i - 1] - e[first], work, 1e-6) << "step " << step[first];
    if (i < e.size()) {
      EXPECT_NEAR(e[i - 1] - e[i], loss, 1e-6) << "strike after step " << step[first];
      ++strikes;
    }
    first = i;
  }
  EXPECT_GE(strikes, 3);
}

TEST(FigureClaims, TelescopicEnergyRisesWhileTheLegShortens) {
  const io::Dataset d = dataset("fig04");
  const auto e = d.numbers("energy"), b2 = d.numbers("b2"), step = d.numbers("step");
  // In each step: from the step start to the shortest leg (the end of shortening) the energy rises.
  std::size_t first = 0, shortest = 0;
  for (std::size_t i = 1; i <= e.size(); ++i) {
    if (i < e.size() && step[i] == step[first]) {
      if (b2[i] < b2[shortest]) shortest = i;
      continue;
    }
    EXPECT_LT(b2[shortest], b2[first]);
    EXPECT_GT(e[shortest], e[first] + 0.1) << "step " << step[first];
    first = shortest = i;
  }
  EXPECT_GT(sidecar("fig04")["energy_rise_while_shortening"].get<double>(), 0.0);
}

// Every claim of paper/claims.toml whose datasets these tests compute (its own, and those its
// explanation reads) must reach its expected verdict: the same file and evaluation as the report.
TEST(FigureClaims, PaperClaimsOnTheseFiguresAreReproduced) {
  int checked = 0;
  for (const figures::Claim& c : figures::load_claims(kSource + "/paper/claims.toml")) {
    static const std::set<std::string> here{"fig02", "fig04", "fig06", "fig07", "fig08", "fig09", "fig10", "fig11"};
    if (!here.count(c.dataset)) continue;
    const auto read = figures::placeholders(c.explanation);
    if (std::any_of(read.begin(), read.end(),
                    [](const auto& p) { return !p.dataset.empty() && !here.count(p.dataset); }))
      continue;
    data_of(c.dataset);
    const figures::ClaimResult r = figures::evaluate(c, work_dir().string());
    EXPECT_LE(static_cast<int>(r.verdict), static_cast<int>(c.expected))
        << c.id << ": ours " << r.ours_text << ", " << figures::to_string(r.verdict);
    ++checked;
  }
  EXPECT_GE(checked, 10);
}
