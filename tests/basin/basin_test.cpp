// Basin of attraction of the Section 6.3 gait: classification, the early-stop rules, thread
// and shard independence, the MPI driver, the ball radius against the paper's 5.38 %.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <optional>
#include <sstream>

#include <sys/wait.h>
#include <unistd.h>
#include <nlohmann/json.hpp>

#include "analysis/basin.hpp"
#include "study/basin.hpp"

using namespace kneewalk;
using namespace kneewalk::analysis;
namespace fs = std::filesystem;

namespace {

const BasinModel& model() {
  static const BasinModel m = make_basin_model(BasinSetup{});
  return m;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

fs::path temp_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("kneewalk_basin_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

struct CmdResult {
  int rc;
  std::string out, err;
};
CmdResult sh(const std::string& cmd, const fs::path& dir) {
  const fs::path o = dir / "stdout.txt", e = dir / "stderr.txt";
  const int st = std::system((cmd + " >" + o.string() + " 2>" + e.string()).c_str());
  return {WIFEXITED(st) ? WEXITSTATUS(st) : -1, slurp(o), slurp(e)};
}
const std::string kCli = KNEEWALK_CLI;

}  // namespace

// ---------------------------------------------------------------------------------------------
TEST(BasinClassify, FixedPointIsAMemberAtOnce) {
  const auto& c = model().classifier;
  const BasinPoint p = c.classify(c.fixed_point());
  EXPECT_EQ(p.cls, BasinClass::Basin);
  EXPECT_EQ(p.steps, 0);
  EXPECT_EQ(p.period, 1);
}

TEST(BasinClassify, NearbyPointConvergesWithinTheLinearRate) {
  // 2 % away: ln(0.02 · 3.5 / 1e-4) / ln(1 / 0.887) ≈ 55 steps at most.
  const auto& c = model().classifier;
  const BasinPoint p = c.classify(c.metric().along(Vec3(1, 1, 1).normalized(), 0.02));
  EXPECT_EQ(p.cls, BasinClass::Basin);
  EXPECT_GT(p.steps, 10);
  EXPECT_LT(p.steps, 60);
}

TEST(BasinClassify, FarAwayPointsFailWithANamedOutcome) {
  const auto& c = model().classifier;
  const double th1 = c.fixed_point()[0];
  // Standing nearly still: the stance leg never passes the vertical.
  EXPECT_EQ(c.classify({th1, 0.1, 0.9}).cls, BasinClass::SteppedBack);
  // Far too fast a stance leg: the swing foot lands before the knee is straight.
  EXPECT_EQ(c.classify({th1, 2.5, 0.9}).cls, BasinClass::SettlingTimeViolated);
  // A large step with a fast swing leg.
  const BasinPoint far = c.classify({-0.02, 2.9, 2.9});
  EXPECT_NE(far.cls, BasinClass::Basin);
  EXPECT_GE(far.steps, 1);
  EXPECT_EQ(far.period, 0);
}

TEST(BasinClassify, StepLimitGivesNotConverged) {
  BasinOptions o;
  o.max_steps = 5;
  const BasinClassifier c(model().classifier.walker(), model().gait.fp.x, o);
  const BasinPoint p = c.classify(c.metric().along(Vec3(0, 1, 0), 0.03));
  EXPECT_EQ(p.cls, BasinClass::NotConverged);
  EXPECT_EQ(p.steps, 5);
}

TEST(BasinClassify, ConvergenceElsewhereIsAnotherGait) {
  // Told that the fixed point sits 10 % off the true one, the classifier sees trajectories
  // settle on a period-1 orbit away from "its" fixed point: another gait of period 1.
  const Vec3 fp = model().gait.fp.x;
  const BasinClassifier c(model().classifier.walker(), RelativeMetric(fp).along(Vec3(0, 0, 1), 0.10));
  const BasinPoint p = c.classify(RelativeMetric(fp).along(Vec3(1, 0, 0), 0.01));
  EXPECT_EQ(p.cls, BasinClass::OtherGait);
  EXPECT_EQ(p.period, 1);
  EXPECT_LT(p.steps, 200);
}

TEST(BasinClassify, CaptureToleranceIsJustifiedByTheLinearisation) {
  // The numbers behind BasinOptions::capture_tol: multipliers, transient growth of J^k in the
  // relative metric, and trajectories from the capture sphere that stay put and converge.
  const auto& g = model().gait;
  const auto& m = model().classifier.metric();
  EXPECT_NEAR(g.fp.spectral_radius(), 0.887, 2e-3);
  const Eigen::Matrix3d S = m.scale.asDiagonal();
  const Eigen::Matrix3d J = S.inverse() * g.fp.jacobian * S;
  Eigen::Matrix3d P = Eigen::Matrix3d::Identity();
  double growth = 1.0;
  for (int k = 1; k < 100; ++k) {
    P = J * P;
    growth = std::max(growth, P.operatorNorm());
  }
  EXPECT_LT(growth, 4.0);
  const double r = model().classifier.options().capture_tol;
  const auto& w = model().classifier.walker();
  for (const Vec3& u : fibonacci_sphere(4)) {
    Vec3 x = m.along(u, r);
    double worst = 0.0;
    for (int n = 0; n < 200; ++n) {
      const MapStep s = poincare_map(w, x);
      ASSERT_TRUE(s.next);
      x = *s.next;
      worst = std::max(worst, m.from_center(x));
    }
    EXPECT_LT(worst, growth * r * 1.05);
    EXPECT_LT(m.from_center(x), 1e-7);  // the integrator's floor is 1.3e-8
  }
}

TEST(BasinClassify, EarlyStopsAgreeWithFull200StepRuns) {
  // Without the capture and cycle shortcuts (capture at the integrator's floor only), every
  // point of a coarse slice keeps its class, except that slow members may need > 200 steps.
  BasinOptions full;
  full.capture_tol = 3e-8;
  full.cycle_tol = 0.0;
  full.max_steps = 400;
  const BasinClassifier slow(model().classifier.walker(), model().gait.fp.x, full);
  const BasinGrid g = paper_slice('b', model().gait.fp.x, 11);
  const auto idx = shard_indices(g.size(), {});
  const auto fast = classify_points(model().classifier, g, idx, 0);
  const auto ref = classify_points(slow, g, idx, 0);
  int members = 0;
  for (std::size_t k = 0; k < idx.size(); ++k) {
    EXPECT_EQ(fast[k].cls, ref[k].cls) << "point " << k;
    members += fast[k].cls == BasinClass::Basin;
  }
  EXPECT_GT(members, 0);
}

// ---------------------------------------------------------------------------------------------
// The predicted tail (BasinOptions::predict_tail, analysis/basin_tail.hpp).
namespace {
BasinClassifier walking_only(const BasinOptions& base = {}) {
  BasinOptions o = base;
  o.predict_tail = false;
  return BasinClassifier(model().classifier.walker(), model().gait.fp.x, o);
}
}  // namespace

TEST(BasinTail, FittedAtTheGaitAndNowhereItCannotBe) {
  const auto& t = model().classifier.tail();
  ASSERT_TRUE(t);
  // The walked map's quartic remainder (≈ 11 s⁴ measured, doubled) and its noise (the floor),
  // at the full entry radius (the remainder shrinks like s⁴ there).
  EXPECT_GT(t->quartic_constant(), 10.0);
  EXPECT_LT(t->quartic_constant(), 60.0);
  EXPECT_EQ(t->entry(), 2e-2);
  EXPECT_LE(t->noise(), 1e-8);
  EXPECT_FALSE(walking_only().tail());
  BasinSetup controlled;
  controlled.control = dfc::Control{2.0, dfc::Feedback::Th1};
  EXPECT_FALSE(make_basin_model(controlled).classifier.tail());
}

TEST(BasinTail, TheBoundHoldsAlongWalkedOrbits) {
  // From points just inside the tail's reach, the walk and the prediction side by side: the
  // bound covers the distance at every step and is still narrow at the capture ball.
  const auto& c = model().classifier;
  const BasinTail& t = *c.tail();
  const auto& m = c.metric();
  int crossings = 0;
  for (const Vec3& u : fibonacci_sphere(12)) {
    double r = 0.02;
    while (!t.contains(m.along(u, r))) r *= 0.9;
    Vec3 walked = m.along(u, r);
    BasinTail::Iterate predicted{walked, 0.0};
    for (int n = 1; n <= 60; ++n) {
      const MapStep s = poincare_map(c.walker(), walked);
      ASSERT_TRUE(s.next);
      const auto p = t.next(predicted);
      ASSERT_TRUE(p) << "the orbit contracts, so it stays where the model was measured";
      walked = *s.next;
      predicted = *p;
      const double gap = m.distance(walked, predicted.x), bound = t.metric_bound(predicted);
      EXPECT_LE(gap, bound) << "direction " << u.transpose() << ", step " << n;
      const double d = m.from_center(predicted.x);
      // Measured 1.1 % of capture_tol there: with the 11 % a step contracts, most crossings are
      // decided by the prediction.
      if (d > 0.9e-4 && d < 1.2e-4) {
        EXPECT_LT(bound, 0.02 * 1e-4) << "a bound this wide would leave most captures undecided";
        ++crossings;
      }
    }
  }
  EXPECT_GT(crossings, 0);
}

TEST(BasinTail, PredictedTailsGiveTheWalksClassesAndSteps) {
  // A coarse slice (members and every failure class near the basin's edge) and rays from the
  // fixed point: the same BasinPoint with and without the prediction.
  const BasinClassifier walk = walking_only();
  const auto& c = model().classifier;
  std::vector<Vec3> points;
  const BasinGrid g = paper_slice('b', c.fixed_point(), 21);
  for (std::size_t i = 0; i < g.size(); ++i) points.push_back(g.point(i));
  for (const Vec3& u : fibonacci_sphere(12))
    for (double r : {0.004, 0.02, 0.05}) points.push_back(c.metric().along(u, r));
  int members = 0;
  for (const Vec3& x : points) {
    const BasinPoint a = c.classify(x), b = walk.classify(x);
    EXPECT_EQ(a, b) << "at " << x.transpose() << ": " << to_string(a.cls) << " " << a.steps << " against "
                    << to_string(b.cls) << " " << b.steps;
    members += b.cls == BasinClass::Basin;
  }
  EXPECT_GT(members, 30);
}

TEST(BasinTail, AnUndecidableTestResumesTheWalk) {
  // A capture radius equal to the least distance among the first 15 predicted iterates: no
  // iterate before it is captured with its bound's margin, and no bound > 0 decides that one, so
  // the classifier walks from the handover and must give the walk's answer.
  const auto& base = model().classifier;
  const BasinTail& t = *base.tail();
  const auto& m = base.metric();
  const Vec3 u = Vec3(1, -1, 1).normalized();
  double r = 0.02;
  while (!t.contains(m.along(u, r))) r *= 0.9;
  const Vec3 x0 = m.along(u, r);
  BasinTail::Iterate it{x0, 0.0};
  double nearest = INFINITY;
  for (int n = 0; n < 15; ++n) {
    it = *t.next(it);
    nearest = std::min(nearest, m.from_center(it.x));
  }
  BasinOptions o;
  o.capture_tol = nearest;
  const BasinClassifier predicting(base.walker(), base.fixed_point(), o);
  ASSERT_TRUE(predicting.tail());
  const BasinPoint p = predicting.classify(x0), w = walking_only(o).classify(x0);
  EXPECT_EQ(p, w);
  EXPECT_EQ(p.cls, BasinClass::Basin);
}

// ---------------------------------------------------------------------------------------------
TEST(BasinGridTest, SlicesFollowThePaper) {
  const Vec3 fp = model().gait.fp.x;
  const BasinGrid a = paper_slice('a', fp, 101), b = paper_slice('b', fp, 101);
  EXPECT_EQ(a.size(), 101u * 101u);
  EXPECT_DOUBLE_EQ(a.point(0)[0], fp[0]);
  EXPECT_DOUBLE_EQ(a.point(a.size() - 1)[1], 3.0);
  EXPECT_DOUBLE_EQ(a.point(a.size() - 1)[2], 3.0);
  EXPECT_DOUBLE_EQ(b.point(100)[0], -0.4);
  EXPECT_DOUBLE_EQ(b.point(0)[2], fp[2]);
  const BasinGrid v = basin_volume(fp, 5);
  EXPECT_EQ(v.size(), 125u);
  EXPECT_EQ(v.indices(124), (std::array<int, 3>{4, 4, 4}));
  EXPECT_THROW(paper_slice('d', fp, 11), std::invalid_argument);
  EXPECT_THROW(paper_slice('a', fp, 0), std::invalid_argument);
}

TEST(BasinShard, ParsesAndRejects) {
  const Shard s = study::basin::parse_shard("2/5");
  EXPECT_EQ(s.index, 2);
  EXPECT_EQ(s.count, 5);
  EXPECT_EQ(shard_indices(12, s), (std::vector<std::size_t>{2, 7}));
  for (const char* bad : {"3/2", "2/2", "-1/2", "1/0", "a/b", "1", "1/2/3", ""})
    EXPECT_THROW(study::basin::parse_shard(bad), std::invalid_argument) << bad;
}

TEST(BasinParallel, IdenticalForAnyThreadCount) {
  const BasinGrid g = paper_slice('c', model().gait.fp.x, 17);
  const auto idx = shard_indices(g.size(), {});
  const auto one = classify_points(model().classifier, g, idx, 1);
  EXPECT_EQ(classify_points(model().classifier, g, idx, 3), one);
  EXPECT_EQ(classify_points(model().classifier, g, idx, 8), one);
}

// ---------------------------------------------------------------------------------------------
// The reference single-process run of slice b at 21 × 21 (16 members), shared by the CLI tests.
const fs::path& reference_run() {
  static const fs::path dir = [] {
    const fs::path d = temp_dir("ref");
    const CmdResult r = sh(kCli + " basin b --res 21 -j 2 --scuffing ignored -o " + (d / "basin.csv").string(), d);
    EXPECT_EQ(r.rc, 0) << r.err;
    return d;
  }();
  return dir;
}

TEST(BasinCli, ShardsMergeToTheSingleRunByteForByte) {
  const fs::path& ref = reference_run();
  const fs::path d = temp_dir("shards");
  std::string parts;
  for (int i = 0; i < 3; ++i) {
    const fs::path p = d / ("part" + std::to_string(i) + ".csv");
    const CmdResult r = sh(kCli + " basin b --res 21 --scuffing ignored -j " + std::to_string(i + 1) + " --shard " +
                               std::to_string(i) + "/3 -o " + p.string(),
                           d);
    ASSERT_EQ(r.rc, 0) << r.err;
    parts = p.string() + " " + parts;  // any order
  }
  const CmdResult m = sh(kCli + " basin-merge " + parts + " -o " + (d / "basin.csv").string(), d);
  ASSERT_EQ(m.rc, 0) << m.err;
  EXPECT_EQ(slurp(d / "basin.csv"), slurp(ref / "basin.csv"));
  EXPECT_EQ(slurp(d / "basin.csv.json"), slurp(ref / "basin.csv.json"));
  // A missing part is an error naming it.
  const CmdResult bad = sh(kCli + " basin-merge " + (d / "part0.csv").string() + " " + (d / "part2.csv").string() +
                               " -o " + (d / "bad.csv").string(),
                           d);
  EXPECT_NE(bad.rc, 0);
  EXPECT_NE(bad.err.find("shard 1/3 is missing"), std::string::npos) << bad.err;
}

TEST(BasinCli, MpiTwoRanksEqualTheSingleRun) {
#ifndef KNEEWALK_MPI_BASIN
  GTEST_SKIP() << "kneewalk-mpi-basin was not built (no MPI)";
#else
  const fs::path& ref = reference_run();
  const fs::path d = temp_dir("mpi");
  const CmdResult r =
      sh(std::string(KNEEWALK_MPIEXEC) + " --oversubscribe --allow-run-as-root -np 2 " + KNEEWALK_MPI_BASIN +
             " b --res 21 --scuffing ignored -j 1 --chunk 7 -o " + (d / "basin.csv").string(),
         d);
  ASSERT_EQ(r.rc, 0) << r.out << r.err;
  EXPECT_EQ(slurp(d / "basin.csv"), slurp(ref / "basin.csv"));
  EXPECT_EQ(slurp(d / "basin.csv.json"), slurp(ref / "basin.csv.json"));
#endif
}

// The MPI driver of `kneewalk mfpt`: two ranks give the single-process run's dataset
// and sidecar byte for byte (the provenance is the same build's).
TEST(BasinCli, MpiMfptTwoRanksEqualTheSingleRun) {
#ifndef KNEEWALK_MPI_MFPT
  GTEST_SKIP() << "kneewalk-mpi-mfpt was not built (no MPI)";
#else
  const fs::path d = temp_dir("mpi-mfpt");
  const std::string args = " --sigma 0.002 --walks 30 --cap 200 --scuffing ignored -o ";
  const CmdResult one = sh(kCli + " mfpt -j 2" + args + (d / "one" / "mfpt.csv").string(), d);
  ASSERT_EQ(one.rc, 0) << one.err;
  const CmdResult r = sh(std::string(KNEEWALK_MPIEXEC) + " --oversubscribe --allow-run-as-root -np 2 " +
                             KNEEWALK_MPI_MFPT + " -j 1" + args + (d / "mpi" / "mfpt.csv").string(),
                         d);
  ASSERT_EQ(r.rc, 0) << r.out << r.err;
  EXPECT_EQ(slurp(d / "mpi" / "mfpt.csv"), slurp(d / "one" / "mfpt.csv"));
  EXPECT_EQ(slurp(d / "mpi" / "mfpt.csv.json"), slurp(d / "one" / "mfpt.csv.json"));
#endif
}

TEST(BasinCli, BadInputIsAOneLineError) {
  const fs::path d = temp_dir("bad");
  for (const std::string& args :
       std::vector<std::string>{"basin b --shard 3/2 -o x.csv", "basin b --res 0", "basin --volume --res 1",
                                "basin b --shard 1/2", "basin-merge -o y.csv " + (d / "none.csv").string()}) {
    const CmdResult r = sh(kCli + " " + args, d);
    EXPECT_NE(r.rc, 0) << args;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << args << ": " << r.err;
    EXPECT_EQ(r.err.rfind("kneewalk: ", 0), 0u) << r.err;
  }
}

// ---------------------------------------------------------------------------------------------
// The paper: "the maximum radius of the ball, which is contained in the basin of attraction,
// centered at the fixed point is 5.38 % in relative error". Our metric: the Euclidean norm of
// the component-wise relative deviations in (θ1, θ̇1, θ̇2). At 500 directions it gives 4.8 %.
//
// Tolerance ±1.0 percentage point: the paper neither prints its metric nor its grid and says
// the radius was "observed from the figures". With the same exit points, the ℓ∞ and ℓ1 norms
// of the relative deviations give 3.3 % and 6.3 %, i.e. the choice of norm alone moves the
// number by ±1.5 points; one cell of a 101-point slice is 2.7 % of θ̇1* and 1.6 % of |θ1*|,
// so a radius read off such a figure is uncertain by ~1 point along the exit direction (which
// lies in the θ1–θ̇1 plane). Fewer directions can only raise the minimum: the reduced count
// here (60, coarser march and capture, ~10 s) stays within 0.3 points of the 500-direction value.
TEST(BasinBall, RadiusMatchesThePaperWithinTheMetricAmbiguity) {
  BasinOptions quick;
  quick.capture_tol = 1e-3;
  const BasinClassifier c(model().classifier.walker(), model().gait.fp.x, quick);
  BallOptions o;
  o.directions = 60;
  o.march = 0.01;
  o.tolerance = 5e-4;
  o.max_radius = 0.3;
  const BallResult r = basin_ball(c, o, 0);
  EXPECT_NEAR(r.radius, 0.0538, 0.010);
  EXPECT_NEAR(r.radius, 0.048, 0.003);  // our own number, as a regression check
  // The nearest exit lowers θ̇1 and raises |θ1|: the swing foot lands before T_set.
  EXPECT_EQ(r.worst_class, BasinClass::SettlingTimeViolated);

  // Verified on the slices: the ball's cross-section with each of the paper's slice planes
  // (a: θ̇1–θ̇2, b: θ1–θ̇1, c: θ1–θ̇2), sampled just inside its radius, is in the basin.
  const int planes[3][2] = {{1, 2}, {0, 1}, {0, 2}};
  for (const auto& pl : planes) {
    for (int k = 0; k < 24; ++k) {
      Vec3 u = Vec3::Zero();
      u[pl[0]] = std::cos(2 * std::numbers::pi * k / 24);
      u[pl[1]] = std::sin(2 * std::numbers::pi * k / 24);
      EXPECT_EQ(c.classify(c.metric().along(u, 0.97 * r.radius)).cls, BasinClass::Basin)
          << "plane " << pl[0] << pl[1] << " angle " << k;
    }
  }
}

// A study reports each phase once with its number of units, then one advance per unit done:
// the basin's one phase over a 3 × 3 slice, whole and as the second of two shards.
TEST(BasinStudy, ReportsOnePhaseAndOneAdvancePerPoint) {
  for (const std::optional<Shard> shard : {std::optional<Shard>{}, std::optional<Shard>{Shard{1, 2}}}) {
    study::basin::Config c;
    c.slices = "a";
    c.res = 3;
    c.shard = shard;
    c.threads = 2;
    std::vector<std::pair<std::string, std::size_t>> phases;
    std::atomic<std::size_t> advances{0};
    const study::basin::Result r = study::basin::run(
        c,
        {[&](const std::string& name, std::size_t units) { phases.emplace_back(name, units); }, [&] { ++advances; }});
    const std::size_t points = r.classified.at(0).indices.size();
    EXPECT_EQ(points, shard ? 4u : 9u);
    ASSERT_EQ(phases.size(), 1u);
    EXPECT_EQ(phases[0].first, "basin");
    EXPECT_EQ(phases[0].second, points);
    EXPECT_EQ(advances.load(), points);
  }
}
