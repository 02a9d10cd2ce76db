// The ball search's minimum_only rounds (BallOptions): the same radius, worst direction and
// minima under other norms as the full march, to the bit, at a reduced resolution (~1 s).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "analysis/basin.hpp"

using namespace kneewalk;
using namespace kneewalk::analysis;

namespace {
double max_norm(const Vec3& u, const RelativeMetric&) { return u.cwiseAbs().maxCoeff(); }
double section_norm(const Vec3& u, const RelativeMetric& m) { return u.cwiseProduct(m.scale).norm() / m.center.norm(); }

// min over the directions of g(exit · u), as a caller reads the ball under the norm g.
double minimum(const BallResult& r, double (*g)(const Vec3&, const RelativeMetric&), const RelativeMetric& m) {
  double best = INFINITY;
  for (const auto& d : r.directions) best = std::min(best, g(d.exit * d.direction, m));
  return best;
}
}  // namespace

TEST(BasinBallRounds, MinimaEqualTheFullMarchToTheBit) {
  BasinOptions quick;
  quick.capture_tol = 1e-3;
  const BasinModel full_model = make_basin_model(BasinSetup{});
  const BasinClassifier c(full_model.classifier.walker(), full_model.gait.fp.x, quick);
  BallOptions o;
  o.directions = 16;
  o.march = 0.01;
  o.tolerance = 1e-3;
  o.max_radius = 0.3;
  const BallResult full = basin_ball(c, o, 2);
  o.minimum_only = true;
  o.gauges = {max_norm, section_norm};
  const BallResult fast = basin_ball(c, o, 2);
  EXPECT_EQ(fast.radius, full.radius);
  EXPECT_EQ(fast.worst_direction, full.worst_direction);
  EXPECT_EQ(fast.worst_class, full.worst_class);
  for (auto g : o.gauges) EXPECT_EQ(minimum(fast, g, c.metric()), minimum(full, g, c.metric()));
  // The rounds stopped some directions (else they saved nothing), each short of its own exit.
  int bounded = 0;
  for (std::size_t k = 0; k < fast.directions.size(); ++k) {
    const BallDirection& f = fast.directions[k];
    if (!f.bounded) {
      EXPECT_EQ(f.exit, full.directions[k].exit) << "direction " << k;
      continue;
    }
    ++bounded;
    EXPECT_LT(f.exit, full.directions[k].exit) << "direction " << k;
  }
  EXPECT_GT(bounded, 0);
  // And the same for any thread count.
  const BallResult one = basin_ball(c, o, 1);
  EXPECT_EQ(one.radius, fast.radius);
  for (std::size_t k = 0; k < one.directions.size(); ++k) EXPECT_EQ(one.directions[k].exit, fast.directions[k].exit);
}
